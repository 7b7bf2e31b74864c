#version 330 core
in vec3 in_position;
uniform mat4 u_model_view;
uniform mat4 u_projection;
out vec3 g_position;
void main() {
vec4 p = u_model_view * vec4(in_position, 1.0);
g_position = p.xyz;
gl_Position = u_projection * p;
}
