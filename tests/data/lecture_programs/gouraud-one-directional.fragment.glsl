#version 330 core
#define FRAGMENT_SHADER 1
#define HAS_DIRECTIONAL 1
#define LIGHT_SUM(P, N, V) (directional_light(0, P, N, V))
#define NUM_LIGHTS 1
#define SHADING_GOURAUD 1
out vec4 frag_colour;
in vec3 v_front;
vec3 shaded() {
return v_front;
}
void main() {
frag_colour = vec4(shaded(), 1.0);
}
