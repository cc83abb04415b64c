// lighting.glsl: the sum of every light's Blinn-Phong terms at one surface point,
// built only from the functions of shading/blinn_phong.glsl (embedded before this
// file). Phong calls it per fragment, Gouraud and flat per vertex.
//
// The program is specialised per scene (raster/shader_source.cpp writes the #defines):
// one loop per light kind with a compile-time count, and the attenuation term only
// when the scene asks for it (ATTENUATION = 1), so no work is done for effects the
// scene lacks. The sum runs over the directional lights, then the point lights, then
// the spot lights, each kind in scene order: scenes/light_order.h's order, in which the
// tracer sums too (keep the loops in it); raster/uniform_layout.cpp packs each kind's
// array in it. Each light is one addLight() step (shading/blinn_phong.glsl).

// position: eye-space surface point (the eye is at the origin); normal: unit.
LightTerms sumOfLights(vec3 position, vec3 normal) {
    vec3 toEye = normalize(-position);
    LightTerms total = noLight();
#if DIRECTIONAL_LIGHTS > 0
    for (int i = 0; i < DIRECTIONAL_LIGHTS; ++i) {
        LightSample light = directionalLight(directionalLights[i].direction,
                                             directionalLights[i].color);
        total = addLight(total, light, normal, toEye, materialDiffuse, materialSpecular, shininess);
    }
#endif
#if POINT_LIGHTS > 0
    for (int i = 0; i < POINT_LIGHTS; ++i) {
#if ATTENUATION
        LightSample light = attenuatedPointLight(pointLights[i].position, pointLights[i].color,
                                                 pointLights[i].attenuation, position);
#else
        LightSample light = pointLight(pointLights[i].position, pointLights[i].color, position);
#endif
        total = addLight(total, light, normal, toEye, materialDiffuse, materialSpecular, shininess);
    }
#endif
#if SPOT_LIGHTS > 0
    for (int i = 0; i < SPOT_LIGHTS; ++i) {
#if ATTENUATION
        LightSample light = spotLight(spotLights[i].position, spotLights[i].direction,
                                      spotLights[i].cosCutoff, spotLights[i].exponent,
                                      spotLights[i].color, spotLights[i].attenuation, position);
#else
        LightSample light = unattenuatedSpotLight(spotLights[i].position, spotLights[i].direction,
                                                  spotLights[i].cosCutoff, spotLights[i].exponent,
                                                  spotLights[i].color, position);
#endif
        total = addLight(total, light, normal, toEye, materialDiffuse, materialSpecular, shininess);
    }
#endif
    return total;
}
