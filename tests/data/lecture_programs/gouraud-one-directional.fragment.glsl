#version 330 core
out vec4 frag_colour;
in vec3 v_front;
vec3 shaded() {
return v_front;
}
void main() {
frag_colour = vec4(shaded(), 1.0);
}
