// The Phong lighting model of docs/lighting-model.md, written once and shared by
// the flat (geometry stage), Gouraud (vertex stage) and Phong (fragment stage)
// programs. Everything is in eye space: the camera at the origin looking down -z.
//
// The prelude defines NUM_LIGHTS, LIGHT_SUM(P, N, V) (the sum of each light's
// function: e.g. point_light(0, P, N, V) + spot_light(1, P, N, V)) and
// HAS_POINT / HAS_DIRECTIONAL / HAS_SPOT, so a program carries only the code
// its scene's lights use.
// Material and light colours arrive premultiplied (kd*Ld, ks*Ls per light, and
// the summed ambient Σ ka*La), computed in float64 on the CPU. Here, as in GLSL,
// vec3 * vec3 is component-wise (the circled dot of docs/lighting-model.md).
//
// Options beyond the lecture and classic mistakes (spec: "Options beyond the
// lecture", "Classic mistakes, on purpose") are defines, each guarding only its
// own code; without any of them this file is the lecture's model, line for line:
//   SPECULAR_BLINN, VIEWER_INFINITE, AMBIENT_ATTENUATED, SOFT_EDGE,
//   MISTAKE_SPECULAR_EVERYWHERE, MISTAKE_NO_RENORMALIZE, MISTAKE_LECTURE_INTERPOLATION.
// Emission and the global ambient need no code: they are constant terms of the
// sum, added into u_ambient in float64 on the CPU.
//
// The terms view (render --terms) draws one term alone: TERMS_AMBIENT (the
// constant terms and each light's ka*La), TERMS_DIFFUSE or TERMS_SPECULAR. With
// none of them defined the program is the sum, exactly as before. A pane's
// variant carries only its term's code (app/render/variant.py also drops the
// options that cannot act on it: AMBIENT_ATTENUATED in the diffuse and specular
// panes, for one).

// Below this length a vector has no direction (same threshold as the float64 reference).
const float DEGENERATE_LENGTH = 1e-12;
// Floor of the attenuation denominator: with a = 0 at d = 0 the light saturates.
const float MIN_ATTENUATION_DENOMINATOR = 1e-30;

#if defined TERMS_DIFFUSE || defined TERMS_SPECULAR
#define u_ambient vec3(0.0)                  // the ambient pane's terms are not in this picture
#else
uniform vec3 u_ambient;                      // emission + ka*global_ambient + Σ ka*La (unless attenuated)
#endif
#ifdef AMBIENT_ATTENUATED
uniform vec3 u_light_ambient[NUM_LIGHTS];    // ka*La, inside att·spot·(…)
#endif
#if !defined TERMS_AMBIENT && !defined TERMS_DIFFUSE
#define LIT_SPECULAR                         // the specular term is in this picture
#endif
#ifdef LIT_SPECULAR
uniform float u_shininess;                   // α
#endif
#if !defined TERMS_AMBIENT && !defined TERMS_SPECULAR
uniform vec3 u_light_diffuse[NUM_LIGHTS];    // kd*Ld
#endif
#ifdef LIT_SPECULAR
uniform vec3 u_light_specular[NUM_LIGHTS];   // ks*Ls
#endif
#if defined HAS_POINT || defined HAS_SPOT
uniform vec3 u_light_position[NUM_LIGHTS];   // eye space
uniform vec3 u_light_attenuation[NUM_LIGHTS]; // (a, b, c)
#endif
#if defined HAS_DIRECTIONAL || defined HAS_SPOT
uniform vec3 u_light_direction[NUM_LIGHTS];  // eye space, unit: the way the light travels
#endif
#ifdef HAS_SPOT
uniform float u_spot_cos_cutoff[NUM_LIGHTS]; // cos δ; below -1 means no cone (δ = 180)
uniform float u_spot_exponent[NUM_LIGHTS];
#endif
#ifdef SOFT_EDGE
uniform float u_spot_cos_inner[NUM_LIGHTS];  // cos γ, γ = δ − edge; equal to cos δ for a hard edge
#endif

// x^a with 0^a = 0 for a > 0 and x^0 = 1: GLSL's pow is undefined for x <= 0.
float pow0(float x, float a) {
    if (a == 0.0) return 1.0;
    return x > 0.0 ? pow(x, a) : 0.0;
}

#if defined TERMS_AMBIENT
// The ambient pane: no light lights the surface (only its ka*La, below).
#elif defined TERMS_DIFFUSE
// The diffuse pane: kd*Ld·max(N·L, 0) alone, whatever the options and mistakes
// (none of them changes the diffuse term; a zero normal gives 0).
vec3 diffuse_specular(int i, vec3 N, vec3 L, vec3 V) {
    return u_light_diffuse[i] * max(dot(N, L), 0.0);
}
#elif defined SPECULAR_BLINN || defined MISTAKE_SPECULAR_EVERYWHERE || defined MISTAKE_LECTURE_INTERPOLATION || defined TERMS_SPECULAR
#if defined SPECULAR_BLINN
// Blinn: (N·H)^α with the halfway vector H (N where L + V has no direction).
float specular_lobe(vec3 N, vec3 L, vec3 V, float n_dot_l) {
    vec3 h = L + V;
    float h_length = length(h);
    vec3 H = h_length > DEGENERATE_LENGTH ? h / h_length : N;
    return pow0(max(dot(N, H), 0.0), u_shininess);
}
#elif defined MISTAKE_LECTURE_INTERPOLATION
// The lecture's listing 1: R = normalize(2N(N·L) − L) from interpolated N and L
// (0 where that has no direction).
float specular_lobe(vec3 N, vec3 L, vec3 V, float n_dot_l) {
    vec3 r = 2.0 * N * n_dot_l - L;
    float r_length = length(r);
    vec3 R = r_length > DEGENERATE_LENGTH ? r / r_length : vec3(0.0);
    return pow0(max(dot(R, V), 0.0), u_shininess);
}
#else
float specular_lobe(vec3 N, vec3 L, vec3 V, float n_dot_l) {
    vec3 R = 2.0 * N * n_dot_l - L;
    return pow0(max(dot(R, V), 0.0), u_shininess);
}
#endif

vec3 diffuse_specular(int i, vec3 N, vec3 L, vec3 V) {
    float n_dot_l = dot(N, L);
#ifdef MISTAKE_SPECULAR_EVERYWHERE
    // On purpose: the highlight is added on the unlit side too. A zero normal
    // (ambient only) still gets none.
    if (all(equal(N, vec3(0.0)))) return vec3(0.0);
#ifdef TERMS_SPECULAR
    return u_light_specular[i] * specular_lobe(N, L, V, n_dot_l);
#else
    return u_light_diffuse[i] * max(n_dot_l, 0.0) + u_light_specular[i] * specular_lobe(N, L, V, n_dot_l);
#endif
#else
    if (n_dot_l <= 0.0) return vec3(0.0);
#ifdef TERMS_SPECULAR
    return u_light_specular[i] * specular_lobe(N, L, V, n_dot_l);
#else
    return u_light_diffuse[i] * n_dot_l + u_light_specular[i] * specular_lobe(N, L, V, n_dot_l);
#endif
#endif
}
#else
// kd*Ld·(N·L) + ks*Ls·(R·V)^α, the specular only on the lit side. N, L, V unit.
vec3 diffuse_specular(int i, vec3 N, vec3 L, vec3 V) {
    float n_dot_l = dot(N, L);
    if (n_dot_l <= 0.0) return vec3(0.0);
    vec3 R = 2.0 * N * n_dot_l - L;  // unit, since N and L are
    return u_light_diffuse[i] * n_dot_l
         + u_light_specular[i] * pow0(max(dot(R, V), 0.0), u_shininess);
}
#endif

#if defined AMBIENT_ATTENUATED && defined TERMS_AMBIENT
// The ambient pane under OpenGL 1.x's rule: each light's ambient, attenuated and cut by the cone.
#define LIGHT_TERMS(i, N, L, V) u_light_ambient[i]
#elif defined AMBIENT_ATTENUATED
// OpenGL 1.x: the light's ambient is attenuated and cut by the cone with the rest.
#define LIGHT_TERMS(i, N, L, V) (u_light_ambient[i] + diffuse_specular(i, N, L, V))
#else
#define LIGHT_TERMS(i, N, L, V) diffuse_specular(i, N, L, V)
#endif

#if defined HAS_POINT || defined HAS_SPOT
// Unit vector from P towards the light; N where the light sits on the point.
vec3 to_light(int i, vec3 P, vec3 N, out float d) {
    vec3 v = u_light_position[i] - P;
    d = length(v);
    return d > DEGENERATE_LENGTH ? v / d : N;
}

float attenuation(int i, float d) {
    vec3 abc = u_light_attenuation[i];
    return 1.0 / max(abc.x + abc.y * d + abc.z * d * d, MIN_ATTENUATION_DENOMINATOR);
}
#endif

#ifdef HAS_POINT
vec3 point_light(int i, vec3 P, vec3 N, vec3 V) {
    float d;
    vec3 L = to_light(i, P, N, d);
    return attenuation(i, d) * LIGHT_TERMS(i, N, L, V);
}
#endif

#ifdef HAS_DIRECTIONAL
vec3 directional_light(int i, vec3 P, vec3 N, vec3 V) {
    return LIGHT_TERMS(i, N, -u_light_direction[i], V);
}
#endif

#if defined HAS_SPOT && defined SOFT_EDGE
// edge · cosθ^e, the edge a smoothstep from the cutoff δ in to γ = δ − edge_deg
// (a hard step where edge_deg = 0); 1 everywhere without a cone.
float spot_factor(int i, vec3 L) {
    float cos_cutoff = u_spot_cos_cutoff[i];
    if (cos_cutoff < -1.5) return 1.0;
    float cos_theta = dot(-L, u_light_direction[i]);
    float cos_inner = u_spot_cos_inner[i];
    float edge;
    if (cos_inner > cos_cutoff) {
        float t = clamp((cos_theta - cos_cutoff) / (cos_inner - cos_cutoff), 0.0, 1.0);
        edge = t * t * (3.0 - 2.0 * t);
    } else {
        edge = cos_theta >= cos_cutoff ? 1.0 : 0.0;
    }
    return edge * pow0(max(cos_theta, 0.0), u_spot_exponent[i]);
}
#elif defined HAS_SPOT
// cosθ^e inside the cone, 0 outside, 1 everywhere without a cone.
float spot_factor(int i, vec3 L) {
    float cos_cutoff = u_spot_cos_cutoff[i];
    if (cos_cutoff < -1.5) return 1.0;
    float cos_theta = dot(-L, u_light_direction[i]);
    return cos_theta >= cos_cutoff ? pow0(max(cos_theta, 0.0), u_spot_exponent[i]) : 0.0;
}
#endif

#ifdef HAS_SPOT

vec3 spot_light(int i, vec3 P, vec3 N, vec3 V) {
    float d;
    vec3 L = to_light(i, P, N, d);
    float spot = spot_factor(i, L);
    if (spot == 0.0) return vec3(0.0);
    return attenuation(i, d) * spot * LIGHT_TERMS(i, N, L, V);
}
#endif

// The final colour clamp(Σ I_light, 0, 1) at eye-space point P with normal n
// (not yet normalised; a zero or non-finite one gets ambient only).
vec3 phong(vec3 P, vec3 n) {
#if defined TERMS_AMBIENT && !defined AMBIENT_ATTENUATED
    return clamp(u_ambient, 0.0, 1.0);  // the ambient pane: the constant terms alone, the same everywhere
}
#else  // each branch closes the function, so the sum's body ends as it always has
    float n_length = length(n);
#ifdef AMBIENT_ATTENUATED
    // Ambient only, each light's still attenuated and cut by its cone (N = 0 lights nothing else).
    if (!(n_length > DEGENERATE_LENGTH) || isinf(n_length))
        return clamp(u_ambient + LIGHT_SUM(P, vec3(0.0), vec3(0.0)), 0.0, 1.0);
#else
    if (!(n_length > DEGENERATE_LENGTH) || isinf(n_length)) return clamp(u_ambient, 0.0, 1.0);
#endif
#ifdef MISTAKE_NO_RENORMALIZE
    vec3 N = n;  // on purpose: the length interpolation left it
#else
    vec3 N = n / n_length;
#endif
#if defined TERMS_AMBIENT || defined TERMS_DIFFUSE
    vec3 V = vec3(0.0);  // this pane's term does not depend on the view
#elif defined VIEWER_INFINITE
    vec3 V = vec3(0.0, 0.0, 1.0);  // every point sees the eye straight along +z
#else
    float p_length = length(P);
    vec3 V = p_length > DEGENERATE_LENGTH ? -P / p_length : N;
#endif
    vec3 sum = u_ambient + LIGHT_SUM(P, N, V);
    return clamp(sum, 0.0, 1.0);
}
#endif

#ifdef MISTAKE_LECTURE_INTERPOLATION
// The lecture's own Phong shader (listing 1), on purpose: L and att·spot are
// evaluated per vertex (the *_vertex functions, called by the prelude's
// LECTURE_VERTEX), interpolated, and used in the fragment without renormalising.
#if defined HAS_POINT
float point_vertex(int i, vec3 P, vec3 N, out vec3 L) {
    float d;
    L = to_light(i, P, N, d);
    return attenuation(i, d);
}
#endif
#if defined HAS_DIRECTIONAL
float directional_vertex(int i, vec3 P, vec3 N, out vec3 L) {
    L = -u_light_direction[i];
    return 1.0;
}
#endif
#if defined HAS_SPOT
float spot_vertex(int i, vec3 P, vec3 N, out vec3 L) {
    float d;
    L = to_light(i, P, N, d);
    return attenuation(i, d) * spot_factor(i, L);
}
#endif

vec3 lecture_phong(vec3 N, vec3 V, vec3 L[NUM_LIGHTS], float att_spot[NUM_LIGHTS]) {
    float n_length = length(N);
    bool has_normal = n_length > DEGENERATE_LENGTH && !isinf(n_length);
    if (!has_normal) N = vec3(0.0);  // ambient only
#ifdef VIEWER_INFINITE
    V = vec3(0.0, 0.0, 1.0);
#endif
    vec3 sum = u_ambient;
    for (int i = 0; i < NUM_LIGHTS; ++i) {
#ifdef TERMS_AMBIENT
        vec3 lit = vec3(0.0);  // the ambient pane: only the light's ka*La below
#else
        vec3 lit = has_normal ? diffuse_specular(i, N, L[i], V) : vec3(0.0);
#endif
#ifdef AMBIENT_ATTENUATED
        lit += u_light_ambient[i];
#endif
        sum += att_spot[i] * lit;
    }
    return clamp(sum, 0.0, 1.0);
}
#endif
