#version 330 core
const float DEGENERATE_LENGTH = 1e-12;
const float MIN_ATTENUATION_DENOMINATOR = 1e-30;
uniform vec3 u_ambient;
uniform float u_shininess;
uniform vec3 u_light_diffuse[1];
uniform vec3 u_light_specular[1];
uniform vec3 u_light_position[1];
uniform vec3 u_light_attenuation[1];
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
vec3 phong(vec3 P, vec3 n) {
float n_length = length(n);
if (!(n_length > DEGENERATE_LENGTH) || isinf(n_length)) return clamp(u_ambient, 0.0, 1.0);
vec3 N = n / n_length;
float p_length = length(P);
vec3 V = p_length > DEGENERATE_LENGTH ? -P / p_length : N;
vec3 sum = u_ambient + (point_light(0, P, N, V));
return clamp(sum, 0.0, 1.0);
}
vec3 face_normal(vec3 p0, vec3 p1, vec3 p2, float front_sign) {
vec3 e1 = p1 - p0;
vec3 e2 = p2 - p0;
vec3 extent = max(abs(e1), abs(e2));
float scale = max(extent.x, max(extent.y, extent.z));
if (!(scale > 0.0)) return vec3(0.0);
return front_sign * cross(e1 / scale, e2 / scale);
}
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
in vec3 g_position[];
uniform float u_front_sign;
flat out vec3 f_front;
flat out vec3 f_back;
void main() {
vec3 face_centre = (g_position[0] + g_position[1] + g_position[2]) / 3.0;
vec3 n = face_normal(g_position[0], g_position[1], g_position[2], u_front_sign);
vec3 front = phong(face_centre, n);
vec3 back = phong(face_centre, -n);
for (int k = 0; k < 3; ++k) {
gl_Position = gl_in[k].gl_Position;
f_front = front;
f_back = back;
EmitVertex();
}
EndPrimitive();
}
