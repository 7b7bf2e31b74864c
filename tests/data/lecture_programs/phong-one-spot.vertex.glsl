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
out vec3 v_position;
out vec3 v_normal;
void main() {
vec4 p = u_model_view * vec4(in_position, 1.0);
v_position = p.xyz;
v_normal = eye_normal();
gl_Position = u_projection * p;
}
