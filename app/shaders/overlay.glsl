// Light markers drawn over the 3D view: lines from small template shapes,
// placed in eye space by u_placement. One shape is parametric: the spot cone,
// whose rim is computed here from δ so a cone slider changes only uniforms.

#if defined VERTEX_SHADER

in vec3 in_shape;              // template space; for the cone (cos φ, sin φ, t): t = 0 apex, 1 rim
uniform mat4 u_placement;      // template -> eye space (rotation, scale, translation)
uniform mat4 u_projection;     // eye -> clip
uniform int u_is_cone;         // 1: in_shape is a cone parameter, not a position
uniform vec2 u_cone;           // (sin δ, cos δ): the rim at slant length 1

void main() {
    vec3 p = in_shape;
    if (u_is_cone == 1) {
        // The cone opens along the template's -z axis (the light's direction).
        p = in_shape.z * vec3(u_cone.x * in_shape.x, u_cone.x * in_shape.y, -u_cone.y);
    }
    gl_Position = u_projection * (u_placement * vec4(p, 1.0));
}

#elif defined FRAGMENT_SHADER

uniform vec3 u_colour;
out vec4 frag_colour;

void main() {
    frag_colour = vec4(u_colour, 1.0);
}

#endif
