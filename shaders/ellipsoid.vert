#version 450 core
// Ellipsoid glyph, one instance per ellipsoid: passes the map from eye space into the
// ellipsoid's unit-sphere space and bounds the silhouette tightly by the bounding box of
// the projected quadric (Sigg et al. 2006, "GPU-based ray-casting of quadratic surfaces").

layout(location = 0) in vec3 centre;      // relative to the data offset
layout(location = 1) in vec4 orientation; // unit quaternion (x, y, z, w): body → world
layout(location = 2) in vec3 radii;       // semi-axes along the body x, y, z axes
layout(location = 3) in vec4 colour;      // RGBA8, normalised: rgb colour, a gloss

out flat vec3 ellipsoidCentre; // eye space
out flat mat3 eyeToUnit;       // eye-space offsets from the centre → unit-sphere space
out flat vec4 glyphColour;

mat3 rotationOf(vec4 q) {
    float x = q.x, y = q.y, z = q.z, w = q.w;
    return mat3(1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y + w * z), 2.0 * (x * z - w * y),
                2.0 * (x * y - w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z + w * x),
                2.0 * (x * z + w * y), 2.0 * (y * z - w * x), 1.0 - 2.0 * (x * x + y * y));
}

// Minkowski-style inner product of the projected quadric, diag(1, 1, 1, -1).
float quadricDot(vec4 a, vec4 b) {
    return dot(a.xyz, b.xyz) - a.w * b.w;
}

// NDC interval of the silhouette along clip row `row`: the roots of
// <r4,r4> x² - 2 <row,r4> x + <row,row> = 0 (tangent planes of the unit sphere).
vec2 quadricInterval(vec4 row, vec4 r4) {
    float a = quadricDot(r4, r4);
    float b = quadricDot(row, r4);
    float c = quadricDot(row, row);
    float root = sqrt(max(b * b - a * c, 0.0));
    float x1 = (b - root) / a, x2 = (b + root) / a;
    return vec2(min(x1, x2), max(x1, x2));
}

void main() {
    glyphColour = colour;
    if (any(lessThanEqual(radii, vec3(0.0))) || dot(orientation, orientation) == 0.0) {
        emitNothing();
        return;
    }
    mat3 axes = mat3(modelView) * rotationOf(normalize(orientation)); // unit, eye space
    vec3 c = (modelView * vec4(centre, 1.0)).xyz;
    ellipsoidCentre = c;
    mat3 semiAxes = mat3(axes[0] * radii.x, axes[1] * radii.y, axes[2] * radii.z);
    eyeToUnit = transpose(mat3(axes[0] / radii.x, axes[1] / radii.y, axes[2] / radii.z));

    ScreenBound bound = boundOfBox(c, semiAxes[0], semiAxes[1], semiAxes[2]);
    if (!bound.unbounded) {
        mat4 unitToClip = projection * mat4(vec4(semiAxes[0], 0.0), vec4(semiAxes[1], 0.0),
                                            vec4(semiAxes[2], 0.0), vec4(c, 1.0));
        vec4 r1 = vec4(unitToClip[0][0], unitToClip[1][0], unitToClip[2][0], unitToClip[3][0]);
        vec4 r2 = vec4(unitToClip[0][1], unitToClip[1][1], unitToClip[2][1], unitToClip[3][1]);
        vec4 r4 = vec4(unitToClip[0][3], unitToClip[1][3], unitToClip[2][3], unitToClip[3][3]);
        vec2 x = quadricInterval(r1, r4), y = quadricInterval(r2, r4);
        bound.lo = vec2(x.x, y.x);
        bound.hi = vec2(x.y, y.y);
        // Its nearest point, not the box's: the support of the ellipsoid along +z.
        bound.frontDepth =
            ndcDepth(c.z + length(vec3(semiAxes[0].z, semiAxes[1].z, semiAxes[2].z)));
    }
    emitQuad(bound);
}
