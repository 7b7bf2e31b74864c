// The "uber" mesh program: one program holding every feature, for the bench's
// "model only what a scene needs" comparison against the specialised variants
// of mesh.glsl. Nothing is chosen by #define here: the light count and types,
// the shading mode and two-sidedness are uniforms, branched on at run time, and
// the geometry stage always runs. Same lighting code (phong.glsl), same inputs,
// same outputs, so it renders the pixels the specialised program does.
//
// The prelude defines NUM_LIGHTS 8 (MAX_LIGHTS), HAS_POINT, HAS_DIRECTIONAL and
// HAS_SPOT (all light code compiled in), and LIGHT_SUM over 8 uber_light calls.

const int SHADING_FLAT = 0;
const int SHADING_GOURAUD = 1;
const int SHADING_PHONG = 2;
const int LIGHT_POINT = 0;
const int LIGHT_DIRECTIONAL = 1;
const int LIGHT_SPOT = 2;

uniform int u_shading;                   // SHADING_*
uniform int u_two_sided;                 // 1: back faces lit with the flipped normal
uniform int u_num_lights;                // lights 0 … u_num_lights-1 are on
uniform int u_light_type[NUM_LIGHTS];    // LIGHT_*

vec3 uber_light(int i, vec3 P, vec3 N, vec3 V);
#include "phong"
#include "face"

// Light i of any type at eye-space P, unit N and V; nothing for an unused slot.
vec3 uber_light(int i, vec3 P, vec3 N, vec3 V) {
    if (i >= u_num_lights) return vec3(0.0);
    int type = u_light_type[i];
    if (type == LIGHT_POINT) return point_light(i, P, N, V);
    if (type == LIGHT_DIRECTIONAL) return directional_light(i, P, N, V);
    return spot_light(i, P, N, V);
}

#if defined VERTEX_SHADER

in vec3 in_position;           // mesh-local, re-centred in float64 before upload
in vec3 in_normal;             // mesh-local; zero where the file's normal was unusable
uniform mat4 u_model_view;     // local -> eye
uniform mat4 u_projection;     // eye -> clip
uniform mat3 u_normal_matrix;  // inverse transpose of model-view's 3x3
out vec3 g_position;           // eye space
out vec3 g_normal;             // eye space, unit or zero
out vec3 g_front;              // Gouraud: clamped vertex colour, normal as given
out vec3 g_back;               // Gouraud: the same with the normal flipped (two-sided)

void main() {
    vec4 p = u_model_view * vec4(in_position, 1.0);
    vec3 n = u_normal_matrix * in_normal;
    float len = length(n);
    n = len > 0.0 ? n / len : vec3(0.0);
    g_position = p.xyz;
    g_normal = n;
    g_front = vec3(0.0);
    g_back = vec3(0.0);
    if (u_shading == SHADING_GOURAUD) {
        g_front = phong(p.xyz, n);
        g_back = u_two_sided != 0 ? phong(p.xyz, -n) : g_front;
    }
    gl_Position = u_projection * p;
}

#elif defined GEOMETRY_SHADER
// Always present. Flat: the model once per triangle at its centroid with the
// face normal, the same colour on all three corners (so smooth interpolation
// keeps it constant). Otherwise the corners pass through.
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
in vec3 g_position[];          // eye space
in vec3 g_normal[];
in vec3 g_front[];
in vec3 g_back[];
uniform float u_front_sign;    // -1 when the model transform mirrors: front and back swap
out vec3 v_position;           // eye space
out vec3 v_normal;             // eye space, unit at the corners
out vec3 v_front;
out vec3 v_back;


void main() {
    bool flat_shading = u_shading == SHADING_FLAT;
    vec3 face_front = vec3(0.0);
    vec3 face_back = vec3(0.0);
    if (flat_shading) {
        vec3 face_centre = (g_position[0] + g_position[1] + g_position[2]) / 3.0;
        vec3 n = face_normal(g_position[0], g_position[1], g_position[2], u_front_sign);
        face_front = phong(face_centre, n);
        face_back = u_two_sided != 0 ? phong(face_centre, -n) : face_front;
    }
    for (int k = 0; k < 3; ++k) {
        gl_Position = gl_in[k].gl_Position;
        v_position = g_position[k];
        v_normal = g_normal[k];
        v_front = flat_shading ? face_front : g_front[k];
        v_back = flat_shading ? face_back : g_back[k];
        EmitVertex();
    }
    EndPrimitive();
}

#elif defined FRAGMENT_SHADER
in vec3 v_position;            // eye space, interpolated
in vec3 v_normal;              // eye space, interpolated: renormalised in phong()
in vec3 v_front;
in vec3 v_back;
out vec4 frag_colour;

vec3 shaded() {
    bool back = u_two_sided != 0 && !gl_FrontFacing;
    if (u_shading == SHADING_PHONG) return phong(v_position, back ? -v_normal : v_normal);
    return back ? v_back : v_front;
}

void main() {
    frag_colour = vec4(shaded(), 1.0);
}
#endif
