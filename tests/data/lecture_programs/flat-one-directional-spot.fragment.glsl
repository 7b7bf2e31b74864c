#version 330 core
out vec4 frag_colour;
flat in vec3 f_front;
vec3 shaded() {
return f_front;
}
void main() {
frag_colour = vec4(shaded(), 1.0);
}
