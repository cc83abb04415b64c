// surface.frag: writes the shaded color and every AOV layer of image/aov.h.
// Output locations and what each component holds: keep in sync with
// raster/aov_targets.h (the C++ table is the source of truth; each program checks
// glGetFragDataLocation against it at link time).

layout(location = 0) out vec4 colorOut;     // R G B, A = 1 (coverage)
layout(location = 1) out vec4 ambientOut;   // ambient + emission, 0
layout(location = 2) out vec4 diffuseOut;   // diffuse, primID
layout(location = 3) out vec4 specularOut;  // specular, objectID
layout(location = 4) out vec4 normalOut;    // N (unit, eye space), 0
layout(location = 5) out vec4 positionOut;  // P (eye space), Z = -P.z

void main() {
#if SHADING_FLAT
    vec3 normal = eyeNormal;
#else
    // Vertex normals that cancel (a mesh folded onto itself: opposite normals at the
    // corners) interpolate to 0 somewhere, and normalize(0) is NaN. There the face
    // normal is used, as the tracer does (raytrace/surface.cpp): the cross product of
    // the surface point's screen derivatives lies along it, towards the viewer, and is
    // turned to the counter-clockwise side for a back face, as Embree's Ng is. The
    // derivatives are taken outside the branch: GLSL leaves them undefined inside
    // non-uniform control flow.
    vec3 face = cross(dFdx(eyePosition), dFdy(eyePosition));
    face = gl_FrontFacing ? face : -face;
    vec3 normal = dot(eyeNormal, eyeNormal) > 0.0f ? normalize(eyeNormal) : normalize(face);
#endif

#if SHADING_PHONG
    vec3 ambient = shadedColor(materialAmbient, materialEmission, noLight());
    LightTerms total = sumOfLights(eyePosition, normal);
#else
    vec3 ambient = vertexAmbient;
    LightTerms total;
    total.diffuse = vertexDiffuse;
    total.specular = vertexSpecular;
#endif
    // ((ambient + emission) + diffuse) + specular, the order shadedColor adds in, so
    // R G B equal the sum of the three layers bit for bit (0 + x = x exactly).
    vec3 color = shadedColor(ambient, vec3(0.0f), total);

    // gl_PrimitiveID counts triangles from 0 within each draw call, one per object:
    // the triangle's index in Object::mesh. Exact as a float up to 2^24.
    colorOut = vec4(color, 1.0f);
    ambientOut = vec4(ambient, 0.0f);
    diffuseOut = vec4(total.diffuse, float(gl_PrimitiveID));
    specularOut = vec4(total.specular, float(objectId));
    normalOut = vec4(normal, 0.0f);
    positionOut = vec4(eyePosition, -eyePosition.z);
}
