// Volume ray-marcher of Kanamori's thesis (2010, sec. 2.4-2.5): one ray per pixel through the splatted
// volume; the first iso crossing, refined by bisection, is shaded with Phong; incandescent glow is
// emitted wherever the glass is and summed along the whole ray. Composed in linear RGB, written sRGB.
// No #version: the renderer puts one before this and after it the main() of raymarch.comp (GL 4.3
// compute) or raymarch.frag (GL 3.3 fragment), which call march_pixel once per pixel.

uniform sampler3D u_volume;      // r: density [-] (1 = glass at rest), g: temperature [degC]
uniform sampler1D u_glow_table;  // cie: black-body XYZ, Y(1000 degC) = 1, over u_glow_range
uniform vec3 u_box_min;          // [m] corner of the volume
uniform vec3 u_box_size;         // [m] extent of the volume
uniform vec3 u_march_min;        // [m] rays are marched only inside this box: the voxels where
uniform vec3 u_march_max;        // [m] the density reaches iso/2 (nothing shows or glows elsewhere)
uniform vec3 u_voxel;            // [m] one voxel along each axis (central differences)
uniform vec2 u_viewport;         // [px]
uniform vec3 u_eye;              // [m]
uniform vec3 u_right, u_up, u_forward;  // [-] orthonormal camera basis
uniform float u_tan_half_fov;    // [-] tan of half the vertical field of view
uniform vec3 u_light_pos;        // [m]
uniform vec3 u_light_color;      // [-] linear RGB
uniform float u_ambient;         // [-]
uniform vec3 u_glass_color;      // [-] linear RGB surface tint
uniform float u_specular;        // [-]
uniform float u_shininess;       // [-] Phong exponent
uniform vec3 u_background;       // [-] linear RGB
uniform float u_iso;             // [-] iso threshold on the density
uniform float u_step;            // [m] ray-march step
uniform int u_max_steps;         // [-] steps that cover the volume's diagonal
uniform int u_glow_mode;         // 0 off, 1 thesis (2.38), 2 cie
uniform vec3 u_thesis_a;         // thesis: q 8 pi h c / lambda^5 per channel
uniform vec3 u_thesis_b;         // [K] thesis: h c / (k lambda) per channel
uniform float u_glow_weight;     // [-] per sample: thesis step/voxel, cie exposure step/(4 cm)
uniform vec2 u_glow_range;       // [degC] cie table: temperature of its first and last texel
uniform float u_glow_texels;     // [-] cie table size
// XYZ -> linear sRGB (IEC 61966-2-1), columns of the matrix.
const mat3 kXyzToSrgb = mat3(3.2406, -0.9689, 0.0557, -1.5372, 1.8758, -0.2040, -0.4986, 0.0415, 1.0570);

float density_at(vec3 p) { return texture(u_volume, (p - u_box_min) / u_box_size).r; }

// Emission only inside the glass (density above iso, a soft edge from iso/2 avoids aliasing),
// proportional to the density so a thinner glass glows less.
vec3 glow_at(vec2 s) {
  float weight = s.r * smoothstep(0.5 * u_iso, u_iso, s.r);
  if (weight <= 0.0) return vec3(0.0);
  if (u_glow_mode == 1) {
    float kelvin = s.g + 273.15;
    if (kelvin < 1.0) return vec3(0.0);
    // (2.38) with Planck's division; the exponent is capped where the term underflows anyway.
    return weight * u_thesis_a / (exp(min(u_thesis_b / kelvin, vec3(80.0))) - 1.0);
  }
  float u = clamp((s.g - u_glow_range.x) / (u_glow_range.y - u_glow_range.x), 0.0, 1.0);
  float texel = (u * (u_glow_texels - 1.0) + 0.5) / u_glow_texels;
  return weight * texture(u_glow_table, texel).rgb;
}

// (2.35)-(2.36) central differences on the density; the surface normal points down the gradient.
vec3 normal_at(vec3 p, vec3 ray) {
  vec3 g = vec3(density_at(p + vec3(u_voxel.x, 0, 0)) - density_at(p - vec3(u_voxel.x, 0, 0)),
                density_at(p + vec3(0, u_voxel.y, 0)) - density_at(p - vec3(0, u_voxel.y, 0)),
                density_at(p + vec3(0, 0, u_voxel.z)) - density_at(p - vec3(0, 0, u_voxel.z)));
  float len = length(g);
  return len > 1e-12 ? -g / len : -ray;
}

vec3 shade(vec3 p, vec3 ray) {
  vec3 n = normal_at(p, ray);
  vec3 to_light = normalize(u_light_pos - p);
  float diffuse = max(dot(n, to_light), 0.0);
  float highlight = pow(max(dot(reflect(-to_light, n), -ray), 0.0), u_shininess);
  return u_light_color * (u_glass_color * (u_ambient + diffuse) + u_specular * highlight);
}

// Bisection between the last sample below iso (t_out) and the first at or above it (t_in), then a
// linear step inside the final bracket: the crossing no longer depends on where the samples fell.
float refine_crossing(vec3 ray, float t_out, float t_in) {
  for (int i = 0; i < 10; ++i) {
    float t_mid = 0.5 * (t_out + t_in);
    if (density_at(u_eye + t_mid * ray) >= u_iso) t_in = t_mid; else t_out = t_mid;
  }
  float d_out = density_at(u_eye + t_out * ray), d_in = density_at(u_eye + t_in * ray);
  float f = d_in > d_out ? clamp((u_iso - d_out) / (d_in - d_out), 0.0, 1.0) : 1.0;
  return mix(t_out, t_in, f);
}

vec3 linear_to_srgb(vec3 c) {
  vec3 low = 12.92 * c;
  vec3 high = 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055;
  return mix(high, low, vec3(lessThanEqual(c, vec3(0.0031308))));
}

// The pixel whose centre is at `frag_coord` [px] (gl_FragCoord.xy of a fragment).
vec4 march_pixel(vec2 frag_coord) {
  vec2 ndc = 2.0 * frag_coord / u_viewport - 1.0;
  float aspect = u_viewport.x / u_viewport.y;
  vec3 ray = normalize(u_forward + ndc.x * aspect * u_tan_half_fov * u_right +
                       ndc.y * u_tan_half_fov * u_up);
  // Slab test; a zero direction component becomes a tiny one so the division stays finite.
  vec3 safe = mix(ray, vec3(1e-20), vec3(lessThan(abs(ray), vec3(1e-20))));
  vec3 t_a = (u_march_min - u_eye) / safe;
  vec3 t_b = (u_march_max - u_eye) / safe;
  vec3 t_near = min(t_a, t_b), t_far = max(t_a, t_b);
  float t0 = max(max(t_near.x, t_near.y), max(t_near.z, 0.0));
  float t1 = min(min(t_far.x, t_far.y), t_far.z);

  vec3 color = u_background;
  vec3 glow = vec3(0.0);
  if (t0 < t1) {
    // Samples at t0 + i step; texture coordinates advance by a constant step.
    vec3 tc = (u_eye + t0 * ray - u_box_min) / u_box_size;
    vec3 dtc = ray * u_step / u_box_size;
    int n = min(int((t1 - t0) / u_step), u_max_steps);
    bool hit = texture(u_volume, tc).r >= u_iso;
    if (hit) color += shade(u_eye + t0 * ray, ray);
    for (int i = 1; i <= n; ++i) {
      vec2 s = texture(u_volume, tc + float(i) * dtc).rg;
      if (u_glow_mode != 0) glow += glow_at(s);
      if (!hit && s.r >= u_iso) {
        float t = t0 + float(i) * u_step;
        color += shade(u_eye + refine_crossing(ray, t - u_step, t) * ray, ray);
        hit = true;
        if (u_glow_mode == 0) break;
      }
    }
  }
  if (u_glow_mode == 1) {
    color += u_glow_weight * glow;
  } else if (u_glow_mode == 2) {
    // Saturating response on X, Y, Z (glow_cie1931.h, cie_glow_display): hot glass whitens.
    color += max(kXyzToSrgb * (1.0 - exp(-u_glow_weight * glow)), vec3(0.0));
  }
  return vec4(linear_to_srgb(clamp(color, 0.0, 1.0)), 1.0);
}
