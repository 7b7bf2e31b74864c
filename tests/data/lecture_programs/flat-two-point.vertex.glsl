#version 330 core
#define VERTEX_SHADER 1
#define HAS_POINT 1
#define LIGHT_SUM(P, N, V) (point_light(0, P, N, V))
#define NUM_LIGHTS 1
#define SHADING_FLAT 1
#define TWO_SIDED 1
in vec3 in_position;
uniform mat4 u_model_view;
uniform mat4 u_projection;
out vec3 g_position;
void main() {
vec4 p = u_model_view * vec4(in_position, 1.0);
g_position = p.xyz;
gl_Position = u_projection * p;
}
