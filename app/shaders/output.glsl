// The value written to the picture (spec: options `output` and `dither`), shared
// by the mesh program and the background pass. Defines: OUTPUT_SRGB, DITHER.

#ifdef OUTPUT_SRGB
// The sRGB transfer function of a clamped linear value x.
vec3 srgb_encode(vec3 x) {
    vec3 low = 12.92 * x;
    vec3 high = 1.055 * pow(max(x, vec3(0.0031308)), vec3(1.0 / 2.4)) - 0.055;
    return mix(high, low, lessThanEqual(x, vec3(0.0031308)));
}
#endif

#ifdef DITHER
uniform vec2 u_pixel_origin;   // the viewport's lower-left corner in the framebuffer
uniform float u_image_height;  // the viewport's height: rows count from its top

// B₈[j][i] from B₂ = [[0, 2], [3, 1]] and B₂ₙ = [[4Bₙ, 4Bₙ+2], [4Bₙ+3, 4Bₙ+1]]:
// the finest bit pair of (i, j) picks the ×16 term, the coarsest the ×1 term.
int bayer2(int i, int j) {
    return (j & 1) == 0 ? 2 * (i & 1) : 3 - 2 * (i & 1);
}

int bayer8(int i, int j) {
    return 16 * bayer2(i, j) + 4 * bayer2(i >> 1, j >> 1) + bayer2(i >> 2, j >> 2);
}

// min(255, floor(255x + (B[j mod 8][i mod 8] + 0.5)/64)) / 255, with (i, j) the
// pixel's column and row from the top-left of the saved image (GL counts rows
// from the bottom of the viewport). The target stores k/255 as k exactly.
vec3 dithered(vec3 x) {
    int i = int(gl_FragCoord.x - u_pixel_origin.x);
    int j = int(u_image_height - (gl_FragCoord.y - u_pixel_origin.y));
    float offset = (float(bayer8(i & 7, j & 7)) + 0.5) / 64.0;
    return min(vec3(255.0), floor(255.0 * x + offset)) / 255.0;
}
#endif

vec3 written_value(vec3 x) {
#ifdef OUTPUT_SRGB
    x = srgb_encode(x);
#endif
#ifdef DITHER
    x = dithered(x);
#endif
    return x;
}
