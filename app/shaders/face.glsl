// The face's geometric normal for flat shading (spec: "normalised cross product
// of its edges, counter-clockwise front"), from eye-space corners. The edges are
// scaled first so tiny meshes do not underflow float32; a zero-area face gets a
// zero normal (ambient only). front_sign is -1 when the transform mirrors.
vec3 face_normal(vec3 p0, vec3 p1, vec3 p2, float front_sign) {
    vec3 e1 = p1 - p0;
    vec3 e2 = p2 - p0;
    vec3 extent = max(abs(e1), abs(e2));
    float scale = max(extent.x, max(extent.y, extent.z));
    if (!(scale > 0.0)) return vec3(0.0);
    return front_sign * cross(e1 / scale, e2 / scale);
}
