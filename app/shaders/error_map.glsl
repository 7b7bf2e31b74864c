// The error view: |current − reference| per pixel as a heat map. Both pictures
// are the renderer's own output (8-bit colour textures, so every value is an
// exact k/255) and their depth textures say where the mesh was drawn. The
// arithmetic is integer, the same as app.analysis.error_stats.heat_colours.

#if defined VERTEX_SHADER
#include "fullscreen"

#elif defined FRAGMENT_SHADER

uniform sampler2D u_current;      // RGBA8, the mode being judged
uniform sampler2D u_reference;    // RGBA8, the same scene shaded per fragment (Phong)
uniform sampler2D u_current_depth;
uniform sampler2D u_reference_depth;
uniform sampler2D u_lut;          // 256×1 RGB8 colour map
uniform int u_scale;              // levels shown as the top colour (>= 1)
uniform vec3 u_uncovered;         // colour where either picture shows background
in vec2 v_uv;
out vec4 frag_colour;

void main() {
    // v_uv is (i + 0.5) / W at a pixel centre: the texel under this pixel.
    ivec2 texel = ivec2(v_uv * vec2(textureSize(u_current, 0)));
    bool covered = texelFetch(u_current_depth, texel, 0).r < 1.0
                && texelFetch(u_reference_depth, texel, 0).r < 1.0;
    if (!covered) {
        frag_colour = vec4(u_uncovered, 1.0);
        return;
    }
    ivec3 a = ivec3(round(texelFetch(u_current, texel, 0).rgb * 255.0));
    ivec3 b = ivec3(round(texelFetch(u_reference, texel, 0).rgb * 255.0));
    ivec3 d = abs(a - b);
    int level = min(max(d.r, max(d.g, d.b)), u_scale);
    int index = min(255, (level * 255 + u_scale / 2) / u_scale);
    frag_colour = vec4(texelFetch(u_lut, ivec2(index, 0), 0).rgb, 1.0);
}

#endif
