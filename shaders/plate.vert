// Viewport image quad: positions arrive in ImGui screen coordinates (pixels, y down),
// texture coordinates in image space [0,1]^2 (row 0 = top of the image).
#version 330 core
layout(location = 0) in vec2 a_screen;
layout(location = 1) in vec2 a_uv;
uniform vec4 u_display;  // display origin (x, y) and size (w, h) in screen pixels
out vec2 v_uv;
void main() {
  vec2 ndc = (a_screen - u_display.xy) / u_display.zw * 2.0 - 1.0;
  gl_Position = vec4(ndc.x, -ndc.y, 0.0, 1.0);
  v_uv = a_uv;
}
