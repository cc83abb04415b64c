// interface.glsl: the values the surface vertex shader hands to the fragment shader,
// declared once for both stages (INTERFACE is `out` in the vertex stage, `in` in the
// fragment stage; raster/shader_source.cpp defines it), so their names, types and
// interpolation qualifiers cannot disagree.
//
// SHADING_PHONG, SHADING_GOURAUD, SHADING_FLAT: exactly one is 1 in a surface program
// (all are 0 in the benchmark's baseline.vert, which hands on Phong's two values).
//   Phong:   position and normal are interpolated (smooth: perspective-correct) and
//            the formula runs per fragment.
//   Gouraud: the formula runs per vertex; its three parts are interpolated (smooth).
//   Flat:    the formula runs per vertex; the fragment takes the provoking vertex's
//            values (flat). GL's provoking vertex is the last one of the triangle
//            (GL_LAST_VERTEX_CONVENTION, the default), as under glShadeModel(GL_FLAT).

#if SHADING_FLAT
#define VERTEX_RESULT flat
#else
#define VERTEX_RESULT smooth
#endif

// Eye-space surface point, interpolated in every mode: the P and Z layers (the point
// seen at the pixel) and Phong's shading point.
smooth INTERFACE vec3 eyePosition;

// Eye-space normal. Phong and Gouraud: normalMatrix * N, not yet normalized: under a
// non-uniform scale its length varies, which weights the interpolation, and the tracer
// interpolates the same vectors (raytrace/surface.cpp); the fragment normalizes. Flat:
// the provoking vertex's unit normal, the one its color was shaded with.
VERTEX_RESULT INTERFACE vec3 eyeNormal;

#if SHADING_GOURAUD || SHADING_FLAT
// The formula's parts at the vertex: ambient + emission, sum of diffuse, sum of
// specular (interpolated separately so each has its own layer).
VERTEX_RESULT INTERFACE vec3 vertexAmbient;
VERTEX_RESULT INTERFACE vec3 vertexDiffuse;
VERTEX_RESULT INTERFACE vec3 vertexSpecular;
#endif
