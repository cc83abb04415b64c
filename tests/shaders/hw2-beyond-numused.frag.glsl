// Bug: lights read beyond numused: the loop runs over all 10 slots, and an unused slot
// (0, 0, 0, 0) is a directional light whose direction normalizes to NaN. On llvmpipe
// max(NaN, 0.0) is 0, so the NaN never reaches the frame: only the probe sees the bug.
#version 330 core
in vec4 myvertex;
in vec3 mynormal;
out vec4 fragColor;

const int numLights = 10;
uniform bool enablelighting;
uniform vec4 lightposn[numLights];
uniform vec4 lightcolor[numLights];
uniform int numused;
uniform vec4 ambient;
uniform vec4 diffuse;
uniform vec4 specular;
uniform vec4 emission;
uniform float shininess;
uniform mat4 modelview;
uniform vec3 color;

vec4 ComputeLight(const in vec3 direction, const in vec4 lightcolor, const in vec3 normal,
                  const in vec3 halfvec, const in vec4 mydiffuse, const in vec4 myspecular,
                  const in float myshininess) {
    float nDotL = dot(normal, direction);
    vec4 lambert = mydiffuse * lightcolor * max(nDotL, 0.0);
    float nDotH = dot(normal, halfvec);
    vec4 phong = myspecular * lightcolor * pow(max(nDotH, 0.0), myshininess);
    return lambert + phong;
}

void main() {
    if (!enablelighting) {
        fragColor = vec4(color, 1.0f);
        return;
    }
    vec4 p = modelview * myvertex;
    vec3 mypos = p.xyz / p.w;
    vec3 eyedirn = normalize(-mypos);
    vec3 normal = normalize(transpose(inverse(mat3(modelview))) * mynormal);
    vec4 result = emission + ambient;
    for (int i = 0; i < numLights; i++) {
        vec3 direction;
        if (lightposn[i].w == 0.0) {
            direction = normalize(lightposn[i].xyz);
        } else {
            direction = normalize(lightposn[i].xyz / lightposn[i].w - mypos);
        }
        vec3 halfvec = normalize(direction + eyedirn);
        result += ComputeLight(direction, lightcolor[i], normal, halfvec, diffuse, specular, shininess);
    }
    fragColor = result;
}
