#version 330 core
#define FRAGMENT_SHADER 1
#define HAS_POINT 1
#define LIGHT_SUM(P, N, V) (point_light(0, P, N, V))
#define NUM_LIGHTS 1
#define SHADING_FLAT 1
#define TWO_SIDED 1
out vec4 frag_colour;
flat in vec3 f_front;
flat in vec3 f_back;
vec3 shaded() {
return gl_FrontFacing ? f_front : f_back;
}
void main() {
frag_colour = vec4(shaded(), 1.0);
}
