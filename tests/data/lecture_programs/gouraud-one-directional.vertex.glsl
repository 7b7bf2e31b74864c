#version 330 core
in vec3 in_position;
uniform mat4 u_model_view;
uniform mat4 u_projection;
in vec3 in_normal;
uniform mat3 u_normal_matrix;
vec3 eye_normal() {
vec3 n = u_normal_matrix * in_normal;
float len = length(n);
return len > 0.0 ? n / len : vec3(0.0);
}
const float DEGENERATE_LENGTH = 1e-12;
const float MIN_ATTENUATION_DENOMINATOR = 1e-30;
uniform vec3 u_ambient;
uniform float u_shininess;
uniform vec3 u_light_diffuse[1];
uniform vec3 u_light_specular[1];
uniform vec3 u_light_direction[1];
float pow0(float x, float a) {
if (a == 0.0) return 1.0;
return x > 0.0 ? pow(x, a) : 0.0;
}
vec3 diffuse_specular(int i, vec3 N, vec3 L, vec3 V) {
float n_dot_l = dot(N, L);
if (n_dot_l <= 0.0) return vec3(0.0);
vec3 R = 2.0 * N * n_dot_l - L;
return u_light_diffuse[i] * n_dot_l
+ u_light_specular[i] * pow0(max(dot(R, V), 0.0), u_shininess);
}
vec3 directional_light(int i, vec3 P, vec3 N, vec3 V) {
return diffuse_specular(i, N, -u_light_direction[i], V);
}
vec3 phong(vec3 P, vec3 n) {
float n_length = length(n);
if (!(n_length > DEGENERATE_LENGTH) || isinf(n_length)) return clamp(u_ambient, 0.0, 1.0);
vec3 N = n / n_length;
float p_length = length(P);
vec3 V = p_length > DEGENERATE_LENGTH ? -P / p_length : N;
vec3 sum = u_ambient + (directional_light(0, P, N, V));
return clamp(sum, 0.0, 1.0);
}
out vec3 v_front;
void main() {
vec4 p = u_model_view * vec4(in_position, 1.0);
vec3 n = eye_normal();
v_front = phong(p.xyz, n);
gl_Position = u_projection * p;
}
