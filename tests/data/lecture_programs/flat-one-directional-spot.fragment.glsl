#version 330 core
#define FRAGMENT_SHADER 1
#define HAS_DIRECTIONAL 1
#define HAS_SPOT 1
#define LIGHT_SUM(P, N, V) (directional_light(0, P, N, V) + spot_light(1, P, N, V))
#define NUM_LIGHTS 2
#define SHADING_FLAT 1
out vec4 frag_colour;
flat in vec3 f_front;
vec3 shaded() {
return f_front;
}
void main() {
frag_colour = vec4(shaded(), 1.0);
}
