#version 450 core
// Arrow glyph in its own frame (axis z from the base at 0 to the tip at L): the nearest of
// the shaft's cylinder, the head's cone, the base disc and the ring where shaft and head
// meet (a disc at the tip instead when the head length is 0: a capped cylinder).
// main() and the shading are glyph_surface.glsl's.

in flat vec3 arrowBase;
in flat vec3 arrowAxis;
in flat float arrowLength;
in flat vec3 arrowShape;
in flat vec4 glyphColour;

// The ray parameters are relative to a point near the glyph: hits count from the eye on.
float nearestAllowed = 0.0;
float nearest = 1e30;
vec3 nearestNormal = vec3(0.0);

void consider(float t, vec3 normal) {
    if (t > nearestAllowed && t < nearest) {
        nearest = t;
        nearestNormal = normal;
    }
}

// A disc of the plane z = `height` between radii `inner` and `outer`, facing `normal`.
void considerRing(vec3 o, vec3 d, float oz, float dz, float height, float inner, float outer,
                  vec3 normal) {
    if (dz == 0.0)
        return;
    float t = (height - oz) / dz;
    vec3 p = o + t * d - (oz + t * dz) * arrowAxis;
    float rr = dot(p, p);
    if (rr >= inner * inner && rr <= outer * outer)
        consider(t, normal);
}

GlyphHit castGlyphRay(vec3 origin, vec3 direction) {
    float len = arrowLength;
    float shaftRadius = arrowShape.x, headRadius = arrowShape.y, headLength = arrowShape.z;
    float shaftEnd = len - headLength;
    // Start from the ray's point nearest the glyph's middle: precision for small glyphs.
    vec3 middle = arrowBase + 0.5 * len * arrowAxis;
    float shift = dot(middle - origin, direction);
    vec3 o = origin + shift * direction - arrowBase;
    vec3 d = direction;
    float oz = dot(o, arrowAxis), dz = dot(d, arrowAxis);
    vec3 oSide = o - oz * arrowAxis, dSide = d - dz * arrowAxis; // across the axis
    float aSide = dot(dSide, dSide);
    nearestAllowed = -shift;
    nearest = 1e30;

    // Shaft: |oSide + t dSide| = r, from the closest approach to the axis.
    if (aSide > 0.0 && shaftEnd > 0.0) {
        float closest = -dot(oSide, dSide) / aSide;
        vec3 perpendicular = oSide + closest * dSide;
        float h = shaftRadius * shaftRadius - dot(perpendicular, perpendicular);
        if (h >= 0.0) {
            float t = closest - sqrt(h / aSide);
            float z = oz + t * dz;
            if (z >= 0.0 && z <= shaftEnd)
                consider(t, (oSide + t * dSide) / shaftRadius);
        }
    }
    considerRing(o, d, oz, dz, 0.0, 0.0, shaftRadius, -arrowAxis);

    if (headLength > 0.0) {
        // Cone with apex at z = L: |side| = k (L - z), k = head radius / head length.
        float k2 = (headRadius / headLength) * (headRadius / headLength);
        float q = len - oz;
        float a = aSide - k2 * dz * dz;
        float b = dot(oSide, dSide) + k2 * q * dz;
        float c = dot(oSide, oSide) - k2 * q * q;
        float disc = b * b - a * c;
        if (disc >= 0.0 && a != 0.0) {
            float root = sqrt(disc);
            for (int i = 0; i < 2; ++i) {
                float t = (-b + (i == 0 ? -root : root)) / a;
                float z = oz + t * dz;
                if (z >= shaftEnd && z <= len)
                    consider(t, normalize(oSide + t * dSide + k2 * (len - z) * arrowAxis));
            }
        }
        // The ring between shaft and head faces the base where the head is wider.
        considerRing(o, d, oz, dz, shaftEnd, min(shaftRadius, headRadius),
                     max(shaftRadius, headRadius),
                     headRadius > shaftRadius ? -arrowAxis : arrowAxis);
    } else {
        considerRing(o, d, oz, dz, len, 0.0, shaftRadius, arrowAxis);
    }
    if (nearest == 1e30)
        return kMiss;
    return GlyphHit(shift + nearest, nearestNormal, glyphColour);
}
