// The Phong lighting model of docs/lighting-model.md, written once and shared by
// the flat (geometry stage), Gouraud (vertex stage) and Phong (fragment stage)
// programs. Everything is in eye space: the camera at the origin looking down -z.
//
// The prelude defines NUM_LIGHTS, LIGHT_SUM(P, N, V) (the sum of each light's
// function: e.g. point_light(0, P, N, V) + spot_light(1, P, N, V)) and
// HAS_POINT / HAS_DIRECTIONAL / HAS_SPOT, so a program carries only the code
// its scene's lights use.
// Material and light colours arrive premultiplied (kd⊙Ld, ks⊙Ls per light, and
// the summed ambient Σ ka⊙La), computed in float64 on the CPU.

// Below this length a vector has no direction (same threshold as the float64 reference).
const float DEGENERATE_LENGTH = 1e-12;
// Floor of the attenuation denominator: with a = 0 at d = 0 the light saturates.
const float MIN_ATTENUATION_DENOMINATOR = 1e-30;

uniform vec3 u_ambient;                      // Σ ka⊙La over all lights
uniform float u_shininess;                   // α
uniform vec3 u_light_diffuse[NUM_LIGHTS];    // kd⊙Ld
uniform vec3 u_light_specular[NUM_LIGHTS];   // ks⊙Ls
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

// x^a with 0^a = 0 for a > 0 and x^0 = 1: GLSL's pow is undefined for x <= 0.
float pow0(float x, float a) {
    if (a == 0.0) return 1.0;
    return x > 0.0 ? pow(x, a) : 0.0;
}

// kd⊙Ld·(N·L) + ks⊙Ls·(R·V)^α, the specular only on the lit side. N, L, V unit.
vec3 diffuse_specular(int i, vec3 N, vec3 L, vec3 V) {
    float n_dot_l = dot(N, L);
    if (n_dot_l <= 0.0) return vec3(0.0);
    vec3 R = 2.0 * N * n_dot_l - L;  // unit, since N and L are
    return u_light_diffuse[i] * n_dot_l
         + u_light_specular[i] * pow0(max(dot(R, V), 0.0), u_shininess);
}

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
    return attenuation(i, d) * diffuse_specular(i, N, L, V);
}
#endif

#ifdef HAS_DIRECTIONAL
vec3 directional_light(int i, vec3 P, vec3 N, vec3 V) {
    return diffuse_specular(i, N, -u_light_direction[i], V);
}
#endif

#ifdef HAS_SPOT
// cosθ^e inside the cone, 0 outside, 1 everywhere without a cone.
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
#endif

// The final colour clamp(Σ I_light, 0, 1) at eye-space point P with normal n
// (not yet normalised; a zero or non-finite one gets ambient only).
vec3 phong(vec3 P, vec3 n) {
    float n_length = length(n);
    if (!(n_length > DEGENERATE_LENGTH) || isinf(n_length)) return clamp(u_ambient, 0.0, 1.0);
    vec3 N = n / n_length;
    float p_length = length(P);
    vec3 V = p_length > DEGENERATE_LENGTH ? -P / p_length : N;
    vec3 sum = u_ambient + LIGHT_SUM(P, N, V);
    return clamp(sum, 0.0, 1.0);
}
