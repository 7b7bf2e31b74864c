// The compare view's wipe: two shading modes of one scene, the first left of
// a vertical divider and the second right of it, with a thin line on the
// divider. Both pictures are the renderer's own output at the view's size.

#if defined VERTEX_SHADER
#include "fullscreen"

#elif defined FRAGMENT_SHADER

uniform sampler2D u_left;         // RGBA8, the mode shown left of the divider
uniform sampler2D u_right;        // RGBA8, the mode shown right of it
uniform int u_split;              // divider: the first column of the right picture
uniform int u_line_width;         // pixels of divider line, centred on u_split
uniform vec3 u_line_colour;
in vec2 v_uv;
out vec4 frag_colour;

void main() {
    ivec2 texel = ivec2(v_uv * vec2(textureSize(u_left, 0)));
    if (abs(2 * (texel.x - u_split) + 1) <= u_line_width) {
        frag_colour = vec4(u_line_colour, 1.0);
        return;
    }
    vec3 colour = texel.x < u_split ? texelFetch(u_left, texel, 0).rgb : texelFetch(u_right, texel, 0).rgb;
    frag_colour = vec4(colour, 1.0);
}

#endif
