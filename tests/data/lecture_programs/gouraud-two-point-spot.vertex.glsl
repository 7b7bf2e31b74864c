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
uniform vec3 u_light_diffuse[2];
uniform vec3 u_light_specular[2];
uniform vec3 u_light_position[2];
uniform vec3 u_light_attenuation[2];
uniform vec3 u_light_direction[2];
uniform float u_spot_cos_cutoff[2];
uniform float u_spot_exponent[2];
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
vec3 to_light(int i, vec3 P, vec3 N, out float d) {
vec3 v = u_light_position[i] - P;
d = length(v);
return d > DEGENERATE_LENGTH ? v / d : N;
}
float attenuation(int i, float d) {
vec3 abc = u_light_attenuation[i];
return 1.0 / max(abc.x + abc.y * d + abc.z * d * d, MIN_ATTENUATION_DENOMINATOR);
}
vec3 point_light(int i, vec3 P, vec3 N, vec3 V) {
float d;
vec3 L = to_light(i, P, N, d);
return attenuation(i, d) * diffuse_specular(i, N, L, V);
}
float spot_factor(int i, vec3 L) {
float cos_cutoff = u_spot_cos_cutoff[i];
if (cos_cutoff < -1.5) return 1.0;
float cos_theta = dot(-L, u_light_direction[i]);
return cos_theta >= cos_cutoff ? pow0(max(cos_theta, 0.0), u_spot_exponent[i]) : 0.0;
}
vec3 spot_light(int i, vec3 P, vec3 N, vec3 V) {
float d;
vec3 L = to_light(i, P, N, d);
float spot = spot_factor(i, L);
if (spot == 0.0) return vec3(0.0);
return attenuation(i, d) * spot * diffuse_specular(i, N, L, V);
}
vec3 phong(vec3 P, vec3 n) {
float n_length = length(n);
if (!(n_length > DEGENERATE_LENGTH) || isinf(n_length)) return clamp(u_ambient, 0.0, 1.0);
vec3 N = n / n_length;
float p_length = length(P);
vec3 V = p_length > DEGENERATE_LENGTH ? -P / p_length : N;
vec3 sum = u_ambient + (point_light(0, P, N, V) + spot_light(1, P, N, V));
return clamp(sum, 0.0, 1.0);
}
out vec3 v_front;
out vec3 v_back;
void main() {
vec4 p = u_model_view * vec4(in_position, 1.0);
vec3 n = eye_normal();
v_front = phong(p.xyz, n);
v_back = phong(p.xyz, -n);
gl_Position = u_projection * p;
}
