// The World view's lines (frustum, lights, cones, probe vectors): world-space
// points with a colour each, drawn twice: dimmed where the mesh hides them,
// then at full strength where they are in front.

#if defined VERTEX_SHADER

in vec3 in_position;           // world space
in vec3 in_colour;
uniform mat4 u_view_projection; // world -> clip, the World view's camera
out vec3 v_colour;

void main() {
    v_colour = in_colour;
    gl_Position = u_view_projection * vec4(in_position, 1.0);
}

#elif defined FRAGMENT_SHADER

in vec3 v_colour;
uniform float u_strength;      // 1 in front of the mesh, less behind it
out vec4 frag_colour;

void main() {
    frag_colour = vec4(v_colour * u_strength, 1.0);
}

#endif
