// probe.frag: evaluates one probe kernel per pixel, for raster/formula_probe.cpp.
// Record r of the input array is pixel (r % RECORDS_PER_ROW, r / RECORDS_PER_ROW);
// its PROBE_INPUTS vec4s are texels x * PROBE_INPUTS + k of that row of an RGBA32F
// texture, read exactly with texelFetch. The kernel (C++-supplied GLSL, embedded after
// this file's declarations and before main) defines
//     void probeKernel(vec4 inputs[PROBE_INPUTS], out vec4 outputs[PROBE_OUTPUTS])
// and its results go to PROBE_OUTPUTS RGBA32F render targets, read back unclamped.

uniform sampler2D probeInputs;

layout(location = 0) out vec4 probeOutputs[PROBE_OUTPUTS];

void probeKernel(vec4 inputs[PROBE_INPUTS], out vec4 outputs[PROBE_OUTPUTS]);

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec4 inputs[PROBE_INPUTS];
    for (int k = 0; k < PROBE_INPUTS; ++k) {
        inputs[k] = texelFetch(probeInputs, ivec2(pixel.x * PROBE_INPUTS + k, pixel.y), 0);
    }
    vec4 outputs[PROBE_OUTPUTS];
    probeKernel(inputs, outputs);
    for (int k = 0; k < PROBE_OUTPUTS; ++k) {
        probeOutputs[k] = outputs[k];
    }
}
