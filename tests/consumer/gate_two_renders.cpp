// Writes two EXRs as a renderer would (a reference and a render that differs by a known
// amount on a known pixel), then gates the second against the first with shadecheck's
// compare library, as a renderer's own CI would. Exits 0 when every check holds.
#include <cstdio>
#include <filesystem>

#include "compare/compare.h"
#include "compare/read_pair.h"
#include "image/exr_io.h"
#include "image/frame.h"

using namespace shadecheck;

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: gate_two_renders DIR\n");
        return 2;
    }
    const std::filesystem::path dir = argv[1];
    image::Frame reference(8, 6);
    image::Frame render(8, 6);
    for (const char* channel : {"R", "G", "B"}) {
        reference.addChannel(channel, 0.25f);
        render.addChannel(channel, 0.25f);
    }
    render.channel("G")[2 * 8 + 5] = 0.75f;  // pixel (5, 2), row 0 at the top: off by 0.5
    image::writeExr(reference, dir / "reference.exr");
    image::writeExr(render, dir / "render.exr");

    const compare::FramePair pair = compare::readPair(dir / "reference.exr", dir / "render.exr");
    compare::CompareOptions options;
    options.thresholds.fail = 0.1;
    const compare::Result result = compare::compare(pair.reference, pair.test, options);
    const bool failed = result.verdict == compare::Verdict::fail;
    const bool located = result.overall.max && result.overall.max->x == 5 && result.overall.max->y == 2 &&
                         result.overall.max->error == 0.5;
    std::printf("verdict %s, max error at (%d, %d)\n", std::string(compare::toString(result.verdict)).c_str(),
                result.overall.max ? result.overall.max->x : -1, result.overall.max ? result.overall.max->y : -1);
    return failed && located ? 0 : 1;
}
