#version 330 core
out vec4 frag_colour;
flat in vec3 f_front;
flat in vec3 f_back;
vec3 shaded() {
return gl_FrontFacing ? f_front : f_back;
}
void main() {
frag_colour = vec4(shaded(), 1.0);
}
