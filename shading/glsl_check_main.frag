// A main() that calls every function of blinn_phong.glsl, to check that the file is
// legal GLSL 3.30 without a GL context (glslang-tools, not a project dependency):
//   (echo '#version 330 core'; cat shading/blinn_phong.glsl shading/glsl_check_main.frag)
//   > /tmp/check.frag && glslangValidator /tmp/check.frag
// Keep in sync: add a call here for every function added to blinn_phong.glsl.
uniform vec3 v;
uniform float s;
out vec4 fragColor;

void main() {
    float scalars = quadraticAttenuation(v, s) + spotFalloff(v, v, s, s)
                    + specularLobe(s, s) + cosinePower(s, s) + lightDistance(v, v);
    LightTerms total = noLight();
    total = addTerms(total, blinnPhong(directionalLight(v, v), v, v, v, v, s));
    total = addTerms(total, blinnPhong(pointLight(v, v, v), v, v, v, v, s));
    total = addTerms(total, blinnPhong(attenuatedPointLight(v, v, v, v), v, v, v, v, s));
    total = addTerms(total, blinnPhong(spotLight(v, v, s, s, v, v, v), v, v, v, v, s));
    total = addLight(total, unattenuatedSpotLight(v, v, s, s, v, v), v, v, v, v, s);
    fragColor = vec4(limitRadiance(shadedColor(v, v, total)) * scalars, 1.0f);
}
