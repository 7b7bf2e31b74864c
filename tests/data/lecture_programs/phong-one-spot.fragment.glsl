#version 330 core
out vec4 frag_colour;
const float DEGENERATE_LENGTH = 1e-12;
const float MIN_ATTENUATION_DENOMINATOR = 1e-30;
uniform vec3 u_ambient;
uniform float u_shininess;
uniform vec3 u_light_diffuse[1];
uniform vec3 u_light_specular[1];
uniform vec3 u_light_position[1];
uniform vec3 u_light_attenuation[1];
uniform vec3 u_light_direction[1];
uniform float u_spot_cos_cutoff[1];
uniform float u_spot_exponent[1];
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
vec3 sum = u_ambient + (spot_light(0, P, N, V));
return clamp(sum, 0.0, 1.0);
}
in vec3 v_position;
in vec3 v_normal;
vec3 shaded() {
vec3 n = v_normal;
return phong(v_position, n);
}
void main() {
frag_colour = vec4(shaded(), 1.0);
}
