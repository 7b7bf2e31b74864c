#version 330 core
out vec4 frag_colour;
in vec3 v_front;
in vec3 v_back;
vec3 shaded() {
return gl_FrontFacing ? v_front : v_back;
}
void main() {
frag_colour = vec4(shaded(), 1.0);
}
