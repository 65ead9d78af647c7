// The march as a fragment shader (GL 3.3): the full-viewport triangle gives one fragment per pixel.
out vec4 frag_color;

void main() { frag_color = march_pixel(gl_FragCoord.xy); }
