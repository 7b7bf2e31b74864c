// The background as a full-viewport pass, for when each pixel's written value
// depends on where it is (dither): a clear cannot do that.
#if defined VERTEX_SHADER
#include "fullscreen"
#elif defined FRAGMENT_SHADER
#include "output"
uniform vec3 u_background;     // linear, as in the scene file
in vec2 v_uv;
out vec4 frag_colour;
void main() {
    frag_colour = vec4(written_value(u_background), 1.0);
}
#endif
