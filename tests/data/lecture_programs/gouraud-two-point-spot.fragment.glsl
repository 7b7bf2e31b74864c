#version 330 core
#define FRAGMENT_SHADER 1
#define HAS_POINT 1
#define HAS_SPOT 1
#define LIGHT_SUM(P, N, V) (point_light(0, P, N, V) + spot_light(1, P, N, V))
#define NUM_LIGHTS 2
#define SHADING_GOURAUD 1
#define TWO_SIDED 1
out vec4 frag_colour;
in vec3 v_front;
in vec3 v_back;
vec3 shaded() {
return gl_FrontFacing ? v_front : v_back;
}
void main() {
frag_colour = vec4(shaded(), 1.0);
}
