// Viewport compositing: backdrop plate, mask tint and the QC layer in one pass.
// u_layers: R = raw mask, G = cleaned mask, B = shape raster (pixel-centre sampling,
// the same raster the metrics use), each 0 or 1. QC compares the shape with the
// cleaned mask: pixels the shape adds and pixels it misses get their own colours.
// In outline mode the cleaned mask is drawn as its edge, about 2 screen px wide (or a
// texel when zoomed in), so the plate stays visible under it.
#version 330 core
in vec2 v_uv;
uniform sampler2D u_layers;
uniform sampler2D u_plate;
uniform int u_has_plate;
uniform float u_plate_opacity;
uniform float u_mask_opacity;
uniform vec4 u_mask_color;
uniform int u_mask_outline;
uniform vec4 u_outline_color;
uniform vec4 u_cleaned_color;  // raw pixels the cleaning removed
uniform int u_qc;
uniform vec4 u_added_color;
uniform vec4 u_missed_color;
uniform float u_qc_opacity;
out vec4 o_color;
void main() {
  vec4 layers = texture(u_layers, v_uv);
  float raw = step(0.5, layers.r);
  float cleaned = step(0.5, layers.g);
  float shape = step(0.5, layers.b);
  vec3 color = vec3(0.055, 0.058, 0.063);  // image area: near black, like a viewer
  if (u_has_plate != 0) color = mix(color, texture(u_plate, v_uv).rgb, u_plate_opacity);
  if (u_mask_outline != 0) {
    vec2 d = max(1.0 / vec2(textureSize(u_layers, 0)), 2.0 * fwidth(v_uv));
    float inside = step(0.5, texture(u_layers, v_uv + vec2(d.x, 0.0)).g) +
                   step(0.5, texture(u_layers, v_uv - vec2(d.x, 0.0)).g) +
                   step(0.5, texture(u_layers, v_uv + vec2(0.0, d.y)).g) +
                   step(0.5, texture(u_layers, v_uv - vec2(0.0, d.y)).g);
    float edge = cleaned * (1.0 - step(3.5, inside));
    color = mix(color, u_cleaned_color.rgb, raw * (1.0 - cleaned) * u_mask_opacity * 0.5);
    color = mix(color, u_outline_color.rgb, edge * min(1.0, 1.6 * u_mask_opacity));
  } else {
    color = mix(color, u_mask_color.rgb, cleaned * u_mask_opacity);
    color = mix(color, u_cleaned_color.rgb, raw * (1.0 - cleaned) * u_mask_opacity);
  }
  if (u_qc != 0) {
    float added = shape * (1.0 - cleaned);
    float missed = cleaned * (1.0 - shape);
    color = mix(color, u_added_color.rgb, added * u_qc_opacity);
    color = mix(color, u_missed_color.rgb, missed * u_qc_opacity);
  }
  o_color = vec4(color, 1.0);
}
