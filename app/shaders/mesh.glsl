// The mesh program, one file for the three shading modes (spec: "Shading modes").
// The prelude defines SHADING_FLAT, SHADING_GOURAUD or SHADING_PHONG, TWO_SIDED
// when back faces are lit with the flipped normal, and the light set of phong.glsl.
// Options and mistakes that act here (each guarding only its own code):
//   MISTAKE_MODEL_VIEW_NORMALS, MISTAKE_AFFINE_INTERPOLATION,
//   MISTAKE_LECTURE_INTERPOLATION (with LECTURE_VERTEX(P, N, V) from the prelude),
//   OUTPUT_SRGB and DITHER (output.glsl).

#ifdef MISTAKE_AFFINE_INTERPOLATION
#define INTERPOLATED noperspective  // on purpose: linear in screen space
#else
#define INTERPOLATED
#endif

#if defined VERTEX_SHADER

in vec3 in_position;           // mesh-local, re-centred in float64 before upload
uniform mat4 u_model_view;     // local -> eye
uniform mat4 u_projection;     // eye -> clip

#ifdef SHADING_FLAT
out vec3 g_position;           // eye space, to the geometry stage
void main() {
    vec4 p = u_model_view * vec4(in_position, 1.0);
    g_position = p.xyz;
    gl_Position = u_projection * p;
}
#else
in vec3 in_normal;             // mesh-local; zero where the file's normal was unusable
#ifndef MISTAKE_MODEL_VIEW_NORMALS
uniform mat3 u_normal_matrix;  // inverse transpose of model-view's 3x3 (the mistake has none)
#endif

// The normal in eye space, unit, or zero when it has no direction.
vec3 eye_normal() {
#ifdef MISTAKE_MODEL_VIEW_NORMALS
    vec3 n = mat3(u_model_view) * in_normal;  // on purpose: not the inverse transpose
#else
    vec3 n = u_normal_matrix * in_normal;
#endif
    float len = length(n);
    return len > 0.0 ? n / len : vec3(0.0);
}
#endif

#ifdef SHADING_GOURAUD
#include "phong"
INTERPOLATED out vec3 v_front; // clamped vertex colour, lit with the normal as given
#ifdef TWO_SIDED
INTERPOLATED out vec3 v_back;  // the same with the normal flipped
#endif
void main() {
    vec4 p = u_model_view * vec4(in_position, 1.0);
    vec3 n = eye_normal();
    v_front = phong(p.xyz, n);
#ifdef TWO_SIDED
    v_back = phong(p.xyz, -n);
#endif
    gl_Position = u_projection * p;
}
#endif

#if defined SHADING_PHONG && defined MISTAKE_LECTURE_INTERPOLATION
// The lecture's Phong vertex shader: L, V and att·spot per vertex, interpolated.
#include "phong"
INTERPOLATED out vec3 v_normal;                  // eye space, unit at the vertices
INTERPOLATED out vec3 v_view;                    // unit at the vertices
INTERPOLATED out vec3 v_to_light[NUM_LIGHTS];    // unit at the vertices
INTERPOLATED out float v_att_spot[NUM_LIGHTS];
void main() {
    vec4 p = u_model_view * vec4(in_position, 1.0);
    v_normal = eye_normal();
    float p_length = length(p.xyz);
    v_view = p_length > DEGENERATE_LENGTH ? -p.xyz / p_length : v_normal;
    LECTURE_VERTEX(p.xyz, v_normal);
    gl_Position = u_projection * p;
}
#elif defined SHADING_PHONG
INTERPOLATED out vec3 v_position; // eye space
INTERPOLATED out vec3 v_normal;   // eye space, unit at the vertices
void main() {
    vec4 p = u_model_view * vec4(in_position, 1.0);
    v_position = p.xyz;
    v_normal = eye_normal();
    gl_Position = u_projection * p;
}
#endif

#elif defined GEOMETRY_SHADER
// Flat shading: the model once per triangle, at its centroid, with the face's
// geometric normal; the whole triangle gets that colour.
#include "phong"
#include "face"
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
in vec3 g_position[];          // eye space
uniform float u_front_sign;    // -1 when the model transform mirrors: front and back swap
flat out vec3 f_front;
#ifdef TWO_SIDED
flat out vec3 f_back;
#endif


void main() {
    vec3 face_centre = (g_position[0] + g_position[1] + g_position[2]) / 3.0;
    vec3 n = face_normal(g_position[0], g_position[1], g_position[2], u_front_sign);
    vec3 front = phong(face_centre, n);
#ifdef TWO_SIDED
    vec3 back = phong(face_centre, -n);
#endif
    for (int k = 0; k < 3; ++k) {
        gl_Position = gl_in[k].gl_Position;
        f_front = front;
#ifdef TWO_SIDED
        f_back = back;
#endif
        EmitVertex();
    }
    EndPrimitive();
}

#elif defined FRAGMENT_SHADER
out vec4 frag_colour;

#if defined SHADING_FLAT
flat in vec3 f_front;
#ifdef TWO_SIDED
flat in vec3 f_back;
#endif
vec3 shaded() {
#ifdef TWO_SIDED
    return gl_FrontFacing ? f_front : f_back;
#else
    return f_front;
#endif
}

#elif defined SHADING_GOURAUD
INTERPOLATED in vec3 v_front;
#ifdef TWO_SIDED
INTERPOLATED in vec3 v_back;
#endif
vec3 shaded() {
#ifdef TWO_SIDED
    return gl_FrontFacing ? v_front : v_back;
#else
    return v_front;
#endif
}

#elif defined MISTAKE_LECTURE_INTERPOLATION
#include "phong"
INTERPOLATED in vec3 v_normal;                   // not renormalised, on purpose
INTERPOLATED in vec3 v_view;
INTERPOLATED in vec3 v_to_light[NUM_LIGHTS];
INTERPOLATED in float v_att_spot[NUM_LIGHTS];
vec3 shaded() {
#ifdef TWO_SIDED
    vec3 N = gl_FrontFacing ? v_normal : -v_normal;
#else
    vec3 N = v_normal;
#endif
    return lecture_phong(N, v_view, v_to_light, v_att_spot);
}

#else
#include "phong"
INTERPOLATED in vec3 v_position; // eye space, interpolated
INTERPOLATED in vec3 v_normal;   // eye space, interpolated: renormalised in phong()
vec3 shaded() {
#ifdef TWO_SIDED
    vec3 n = gl_FrontFacing ? v_normal : -v_normal;
#else
    vec3 n = v_normal;
#endif
    return phong(v_position, n);
}
#endif

#if defined OUTPUT_SRGB || defined DITHER
#include "output"
void main() {
    frag_colour = vec4(written_value(shaded()), 1.0);
}
#else
void main() {
    frag_colour = vec4(shaded(), 1.0);
}
#endif
#endif
