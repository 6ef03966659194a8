#version 450 core
// Ellipsoid glyph: the view ray, mapped into the ellipsoid's unit-sphere space, meets the
// unit sphere; the normal is the sphere's normal mapped back by the inverse transpose.
// main() and the shading are glyph_surface.glsl's.

in flat vec3 ellipsoidCentre;
in flat mat3 eyeToUnit;
in flat vec4 glyphColour;

GlyphHit castGlyphRay(vec3 origin, vec3 direction) {
    // Start from the ray's point nearest the centre: small glyphs far from the eye keep
    // their precision in float.
    float shift = dot(ellipsoidCentre - origin, direction);
    vec3 o = eyeToUnit * (origin + shift * direction - ellipsoidCentre);
    vec3 d = eyeToUnit * direction;
    float dd = dot(d, d);
    // Closest approach to the unit sphere's centre, then back by the half chord.
    float closest = -dot(o, d) / dd;
    vec3 perpendicular = o + closest * d;
    float h = 1.0 - dot(perpendicular, perpendicular);
    if (h < 0.0)
        return kMiss;
    float t = closest - sqrt(h / dd);
    if (shift + t <= 0.0)
        return kMiss; // behind the eye, or the eye inside
    vec3 unitPoint = o + t * d;
    vec3 normal = normalize(transpose(eyeToUnit) * unitPoint);
    return GlyphHit(shift + t, normal, glyphColour);
}
