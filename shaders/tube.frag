#version 450 core
// Tube segment: the nearest of the two end spheres and the cone tangent to both (between its
// two circles of tangency); colour interpolated along the axis. main() and the shading are
// glyph_surface.glsl's.

in flat vec4 segmentStart;
in flat vec4 segmentEnd;
in flat vec4 segmentStartColour;
in flat vec4 segmentEndColour;

// The entry distance of a ray (o relative to the sphere's centre) into a sphere of radius r;
// 1e30 on a miss.
float sphereEntry(vec3 o, vec3 d, float r) {
    float closest = -dot(o, d);
    vec3 perpendicular = o + closest * d;
    float h = r * r - dot(perpendicular, perpendicular);
    return h < 0.0 ? 1e30 : closest - sqrt(h);
}

GlyphHit castGlyphRay(vec3 origin, vec3 direction) {
    vec3 a = segmentStart.xyz, b = segmentEnd.xyz;
    float ra = segmentStart.w, rb = segmentEnd.w;
    // Start from the ray's point nearest the segment's middle: precision for thin tubes.
    float shift = dot(0.5 * (a + b) - origin, direction);
    vec3 o = origin + shift * direction - a;
    vec3 d = direction;
    float len = length(b - a);
    vec3 axis = len > 0.0 ? (b - a) / len : vec3(0.0, 0.0, 1.0);

    float t = 1e30;
    vec3 normal = vec3(0.0);
    float tA = sphereEntry(o, d, ra);
    if (tA < t) {
        t = tA;
        normal = (o + t * d) / ra;
    }
    float tB = sphereEntry(o - (b - a), d, rb);
    if (tB < t) {
        t = tB;
        normal = (o - (b - a) + t * d) / rb;
    }
    // The tangent cone exists unless one sphere holds the other. Its half-angle φ has
    // sin φ = (ra - rb) / len; its radius at axial z is (ra - z sin φ) / cos φ, and it touches
    // the spheres at z = ra sin φ and z = len + rb sin φ.
    if (len > abs(ra - rb)) {
        float sinPhi = (ra - rb) / len;
        float cosPhi = sqrt(1.0 - sinPhi * sinPhi);
        float alpha = ra / cosPhi, beta = sinPhi / cosPhi; // radius = alpha - beta z
        float oz = dot(o, axis), dz = dot(d, axis);
        vec3 oSide = o - oz * axis, dSide = d - dz * axis;
        float rho0 = alpha - beta * oz; // cone radius at the shifted origin's z
        float qa = dot(dSide, dSide) - beta * beta * dz * dz;
        float qb = dot(oSide, dSide) + beta * dz * rho0;
        float qc = dot(oSide, oSide) - rho0 * rho0;
        float disc = qb * qb - qa * qc;
        if (disc >= 0.0 && qa != 0.0) {
            float root = sqrt(disc);
            for (int i = 0; i < 2; ++i) {
                float tc = (-qb + (i == 0 ? -root : root)) / qa;
                float z = oz + tc * dz;
                if (tc < t && z >= ra * sinPhi && z <= len + rb * sinPhi) {
                    t = tc;
                    normal = normalize(oSide + tc * dSide + beta * (alpha - beta * z) * axis);
                }
            }
        }
    }
    if (t == 1e30 || shift + t <= 0.0)
        return kMiss;
    float along = len > 0.0 ? clamp(dot(o + t * d, axis) / len, 0.0, 1.0) : 0.0;
    return GlyphHit(shift + t, normal, mix(segmentStartColour, segmentEndColour, along));
}
