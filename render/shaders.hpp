#pragma once
// GLSL 330 sources for the frame renderer.

namespace granudamp::shaders {

// Sphere impostors: one quad per instance, expanded around the centre in view space.
inline constexpr const char* kSphereVertex = R"(#version 330 core
layout(location = 0) in vec2 corner;
layout(location = 1) in vec4 sphere;       // centre (m, lab), radius
layout(location = 2) in vec3 colour;
layout(location = 3) in vec4 orientation;  // quaternion w, x, y, z
uniform mat4 view;
uniform mat4 projection;
uniform bool orthographic;
out vec3 fragQuad;
flat out vec3 fragCentre;
flat out float fragRadius;
flat out vec3 fragColour;
flat out vec4 fragOrientation;
void main() {
  vec4 centre = view * vec4(sphere.xyz, 1.0);
  float grow = orthographic ? 1.1 : 1.3;  // room for the edge pixel and the perspective bulge
  // The quad sits in front of the whole sphere (view z + r), so every hit lies behind it, as
  // the depth_greater declaration promises (drivers may then keep early depth tests).
  vec3 p = centre.xyz + vec3(corner * sphere.w * grow, sphere.w);
  fragQuad = p;
  fragCentre = centre.xyz;
  fragRadius = sphere.w;
  fragColour = colour;
  fragOrientation = orientation;
  gl_Position = projection * vec4(p, 1.0);
}
)";

inline constexpr const char* kSphereFragment = R"(#version 330 core
#extension GL_ARB_conservative_depth : enable
layout(depth_greater) out float gl_FragDepth;
in vec3 fragQuad;
flat in vec3 fragCentre;
flat in float fragRadius;
flat in vec3 fragColour;
flat in vec4 fragOrientation;
uniform mat4 projection;
uniform mat3 viewRotation;  // lab -> view
uniform bool orthographic;
uniform bool marks;
out vec4 outColour;
vec3 rotateInverse(vec4 q, vec3 v) {  // conj(q) v q: lab -> body
  vec3 u = -q.yzw;
  return v + 2.0 * cross(u, cross(u, v) + q.x * v);
}
void main() {
  vec3 origin = orthographic ? vec3(fragQuad.xy, 0.0) : vec3(0.0);
  vec3 dir = orthographic ? vec3(0.0, 0.0, -1.0) : normalize(fragQuad);
  vec3 oc = origin - fragCentre;
  float b = dot(dir, oc);
  float miss = dot(oc, oc) - b * b;           // squared distance of the ray from the centre
  float distance = sqrt(max(miss, 0.0));
  // Analytic edge coverage, so alpha-to-coverage smooths the silhouette.
  float coverage = clamp((fragRadius - distance) / max(fwidth(distance), 1e-12) + 0.5, 0.0, 1.0);
  if (coverage <= 0.0) discard;
  float h = max(fragRadius * fragRadius - miss, 0.0);
  vec3 hit = origin + dir * (-b - sqrt(h));
  vec3 normal = normalize(hit - fragCentre);
  vec4 clip = projection * vec4(hit, 1.0);
  gl_FragDepth = 0.5 * (clip.z / clip.w) + 0.5;
  vec3 light = normalize(vec3(0.35, 0.75, 0.55));
  float diffuse = max(dot(normal, light), 0.0);
  float specular = pow(max(dot(normal, normalize(light + vec3(0.0, 0.0, 1.0))), 0.0), 40.0);
  vec3 base = fragColour;
  if (marks) {  // a band around the body's x axis: rolling along x (about z) turns it
    vec3 body = rotateInverse(fragOrientation, transpose(viewRotation) * normal);
    if (abs(body.x) < 0.16) base *= 0.45;
  }
  outColour = vec4(base * (0.28 + 0.72 * diffuse) + 0.25 * specular, coverage);
}
)";

// Flat-coloured geometry in the lab frame (cavity faces and edges).
inline constexpr const char* kFlatVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 viewProjection;
uniform vec3 offset;
void main() { gl_Position = viewProjection * vec4(position + offset, 1.0); }
)";

inline constexpr const char* kFlatFragment = R"(#version 330 core
uniform vec4 colour;
out vec4 outColour;
void main() { outColour = colour; }
)";

// Screen-space overlay in pixels: colour bar (per-vertex colour) and text (glyph atlas).
inline constexpr const char* kOverlayVertex = R"(#version 330 core
layout(location = 0) in vec2 pixel;
layout(location = 1) in vec4 colour;
layout(location = 2) in vec2 uv;
uniform vec2 viewport;
out vec4 fragColour;
out vec2 fragUv;
void main() {
  fragColour = colour;
  fragUv = uv;
  gl_Position = vec4(2.0 * pixel.x / viewport.x - 1.0, 1.0 - 2.0 * pixel.y / viewport.y, 0.0, 1.0);
}
)";

inline constexpr const char* kOverlayFragment = R"(#version 330 core
in vec4 fragColour;
in vec2 fragUv;
uniform sampler2D glyphs;
uniform bool textured;
out vec4 outColour;
void main() {
  float alpha = textured ? texture(glyphs, fragUv).r : 1.0;
  outColour = vec4(fragColour.rgb, fragColour.a * alpha);
}
)";

}  // namespace granudamp::shaders
