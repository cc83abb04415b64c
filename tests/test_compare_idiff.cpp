// Parity with OpenImageIO's idiff: on image pairs written here as EXR and PNG, the
// figures compare/ computes equal the ones idiff prints, to idiff's printed precision;
// and where idiff has known bugs (../shared/PLATFORM_FACTS.md, "Peers") we show the bug
// and that compare/ does not copy it. Skipped when idiff is not installed.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "compare/compare.h"
#include "compare/not_comparable.h"
#include "image/exr_io.h"
#include "image/png_io.h"
#include "report/text_report.h"
#include "support/run_command.h"

namespace shadecheck::compare {
namespace {

using namespace shadecheck::report;  // the writers of the results under test

namespace fs = std::filesystem;
using image::Frame;
using test_support::runCommand;

bool idiffInstalled() { return runCommand("command -v idiff").exitCode == 0; }

// What idiff -v prints (and what formatText prints in idiff's words).
struct Printed {
    std::optional<std::string> mean, rms, psnr, maxError;
    std::optional<int> maxX, maxY;
    std::string maxChannel;
    std::vector<std::string> referenceValues, testValues;
    struct Over {
        std::size_t pixels = 0;
        std::string percent;
        std::string threshold;
    };
    std::vector<Over> over;  // the warn line, then the fail line
    std::string verdict;     // PASS, WARNING, FAILURE
};

std::vector<std::string> splitValues(const std::string& list) {
    std::vector<std::string> values;
    std::stringstream in(list);
    std::string value;
    while (std::getline(in, value, ',')) {
        std::size_t start = value.find_first_not_of(' ');
        values.push_back(value.substr(start));
    }
    return values;
}

Printed parse(const std::string& text) {
    static const std::regex figure(R"(^  (Mean error|RMS error|Peak SNR) = (\S+)$)");
    static const std::regex maxLine(
        R"(^  Max error  = (\S+)(?: @ \((\d+), (\d+), (\S+)\)  values are (.*) vs (.*))?$)");
    static const std::regex overLine(R"(^  (\d+) pixels \((\S+)%\) over (\S+)$)");
    Printed p;
    std::stringstream in(text);
    std::string line;
    std::smatch m;
    while (std::getline(in, line)) {
        if (std::regex_match(line, m, figure)) {
            std::optional<std::string>& slot =
                m[1] == "Mean error" ? p.mean : m[1] == "RMS error" ? p.rms : p.psnr;
            slot = m[2];
        } else if (std::regex_match(line, m, maxLine)) {
            p.maxError = m[1];
            if (m[2].matched) {
                p.maxX = std::stoi(m[2]);
                p.maxY = std::stoi(m[3]);
                p.maxChannel = m[4];
                p.referenceValues = splitValues(m[5]);
                p.testValues = splitValues(m[6]);
            }
        } else if (std::regex_match(line, m, overLine)) {
            p.over.push_back({std::stoul(m[1]), m[2], m[3]});
        } else if (line == "PASS" || line == "WARNING" || line == "FAILURE") {
            p.verdict = line;
        }
    }
    return p;
}

// |ours - printed| within half a unit of the printed value's last digit: "equal to the
// printed precision" (digits = significant digits of %g).
void expectPrintedEqual(double ours, const std::optional<std::string>& printed, int digits,
                        const std::string& what) {
    ASSERT_TRUE(printed) << what << " not printed";
    if (*printed == "inf" || *printed == "-inf" || *printed == "nan") {
        char buffer[32];
        std::snprintf(buffer, sizeof buffer, "%g", ours);
        EXPECT_EQ(std::string(buffer), *printed) << what;
        return;
    }
    double value = std::stod(*printed);
    double tolerance = 0.0;
    if (value != 0.0) {
        int exponent = static_cast<int>(std::floor(std::log10(std::fabs(value))));
        tolerance = 0.5 * std::pow(10.0, exponent - (digits - 1)) * (1 + 1e-9);
    }
    EXPECT_LE(std::fabs(ours - value), tolerance)
        << what << ": ours " << ours << ", idiff printed " << *printed;
}

fs::path scratch() {
    fs::path dir = fs::temp_directory_path() / ("shadecheck-idiff-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir;
}

struct Case {
    std::string name;
    std::string idiffOptions;  // as idiff spells them
    CompareOptions options;    // the same thresholds for compare()
};

// Runs idiff -v (which prints the figures whatever the verdict) and compare() on the
// same files, and checks every printed figure.
void expectParity(const fs::path& refPath, const fs::path& testPath, const Case& c,
                  Frame (*decode)(const fs::path&)) {
    SCOPED_TRACE(c.name);
    test_support::CommandResult run = runCommand("idiff -v " + c.idiffOptions + " '" +
                                                 refPath.string() + "' '" + testPath.string() + "'");
    ASSERT_GE(run.exitCode, 0) << run.err;
    Printed theirs = parse(run.out);
    ASSERT_EQ(theirs.over.size(), 2u) << run.out;

    Result r = compare(decode(refPath), decode(testPath), c.options);
    const ErrorStats& s = r.overall;
    ASSERT_TRUE(s.mean && s.max) << s;
    expectPrintedEqual(*s.mean, theirs.mean, 6, "mean");
    expectPrintedEqual(*s.rms, theirs.rms, 6, "rms");
    expectPrintedEqual(*s.psnr, theirs.psnr, 6, "psnr");
    expectPrintedEqual(s.max->error, theirs.maxError, 6, "max error");
    if (s.max->error > 0) {
        ASSERT_TRUE(theirs.maxX) << run.out;
        EXPECT_EQ(s.max->x, *theirs.maxX);
        EXPECT_EQ(s.max->y, *theirs.maxY);
        EXPECT_EQ(s.max->channel, theirs.maxChannel);
        ASSERT_EQ(theirs.referenceValues.size(), s.max->reference.size()) << run.out;
        for (std::size_t i = 0; i < s.max->reference.size(); ++i) {
            EXPECT_EQ(s.max->reference[i], std::stof(theirs.referenceValues[i])) << i;
            EXPECT_EQ(s.max->test[i], std::stof(theirs.testValues[i])) << i;
        }
    }
    EXPECT_EQ(s.warnPixels, theirs.over[0].pixels) << run.out;
    EXPECT_EQ(s.failPixels, theirs.over[1].pixels) << run.out;
    expectPrintedEqual(*s.warnPercent, theirs.over[0].percent, 3, "warn percent");
    expectPrintedEqual(*s.failPercent, theirs.over[1].percent, 3, "fail percent");

    // Our text says the same in the same words, and where idiff has no bug in play the
    // verdict and exit code agree too.
    Printed ours = parse(formatText(r, refPath.string(), testPath.string()));
    EXPECT_EQ(ours.mean, theirs.mean);
    EXPECT_EQ(ours.rms, theirs.rms);
    EXPECT_EQ(ours.psnr, theirs.psnr);
    EXPECT_EQ(ours.maxError, theirs.maxError);
    EXPECT_EQ(ours.referenceValues, theirs.referenceValues);
    EXPECT_EQ(ours.testValues, theirs.testValues);
    ASSERT_EQ(ours.over.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_EQ(ours.over[i].pixels, theirs.over[i].pixels);
        EXPECT_EQ(ours.over[i].percent, theirs.over[i].percent);
        EXPECT_EQ(ours.over[i].threshold, theirs.over[i].threshold);
    }
    EXPECT_EQ(ours.verdict, theirs.verdict) << run.out;
    EXPECT_EQ(exitCode(r.verdict), run.exitCode) << run.out;
}

Frame readAsIs(const fs::path& path) { return image::readImage(path); }

// image::readImage decodes an 8-bit level as level / 255 correctly rounded; OpenImageIO
// computes level * (1.0f / 255) in float, which differs by one ulp on 126 of the 256
// levels (measured with oiiotool -d float). Those ulps show in idiff's sixth digit, so
// for PNG pairs the statistics are checked on OpenImageIO's decoding of the same levels.
Frame readAsOpenImageIO(const fs::path& path) {
    Frame frame = image::readImage(path);
    for (const std::string& name : frame.channelNames()) {
        for (float& v : frame.channel(name)) v = std::round(v * 255.0f) * (1.0f / 255.0f);
    }
    return frame;
}

// A smooth RGB image, values in [lo, hi].
Frame smooth(int width, int height, float lo, float hi, int seed) {
    Frame f(width, height);
    for (int c = 0; c < 3; ++c) {
        std::span<float> p = f.addChannel(std::string(1, "RGB"[c]));
        for (int y = 0; y < height; ++y) {
            for (int x = 0; x < width; ++x) {
                double t = 0.5 + 0.5 * std::sin(0.11 * x * (c + 1) + 0.07 * y + seed);
                p[static_cast<std::size_t>(y) * width + x] = static_cast<float>(lo + (hi - lo) * t);
            }
        }
    }
    return f;
}

// The reference with deterministic small noise everywhere and a few large outliers.
Frame perturbed(const Frame& reference, float noise, int seed) {
    Frame f = reference;
    unsigned state = 12345u + static_cast<unsigned>(seed);
    for (const std::string& name : f.channelNames()) {
        std::span<float> p = f.channel(name);
        for (std::size_t i = 0; i < p.size(); ++i) {
            state = state * 1664525u + 1013904223u;  // an LCG: the same pairs on every run
            float u = static_cast<float>(state >> 8) / 16777216.0f - 0.5f;
            p[i] += noise * u;
            if (state % 997 == 0) p[i] += 40 * noise;
        }
    }
    return f;
}

CompareOptions thresholds(double warn, double fail) {
    CompareOptions o;
    o.thresholds.warn = warn;
    o.thresholds.fail = fail;
    return o;
}

class IdiffParity : public ::testing::Test {
protected:
    void SetUp() override {
        if (!idiffInstalled()) GTEST_SKIP() << "idiff (openimageio-tools) is not installed";
        dir = scratch();
    }
    void TearDown() override {
        if (!dir.empty()) fs::remove_all(dir);
    }
    std::pair<fs::path, fs::path> writeExrPair(const std::string& name, const Frame& ref,
                                               const Frame& test) {
        fs::path a = dir / (name + "-ref.exr");
        fs::path b = dir / (name + "-test.exr");
        image::writeExr(ref, a);
        image::writeExr(test, b);
        return {a, b};
    }
    fs::path dir;
};

TEST_F(IdiffParity, DefaultThresholdsOnAnExrPair) {
    Frame ref = smooth(64, 48, 0.0f, 1.0f, 1);
    auto [a, b] = writeExrPair("default", ref, perturbed(ref, 0.002f, 1));
    expectParity(a, b, {"default", "", {}}, readAsIs);
}

TEST_F(IdiffParity, WarnFailAndPercentThresholds) {
    Frame ref = smooth(64, 48, 0.0f, 1.0f, 2);
    auto [a, b] = writeExrPair("thresholds", ref, perturbed(ref, 0.004f, 2));
    // Failures tolerated by -failpercent, warnings over -warnpercent: WARNING in both.
    CompareOptions o = thresholds(0.0015, 0.01);
    o.thresholds.failPercent = 5;
    o.thresholds.warnPercent = 10;
    expectParity(a, b, {"percent", "-warn 0.0015 -fail 0.01 -failpercent 5 -warnpercent 10", o},
                 readAsIs);
    // Over -failpercent: FAILURE in both.
    o.thresholds.failPercent = 0.05;
    expectParity(a, b, {"percent-fail", "-warn 0.0015 -fail 0.01 -failpercent 0.05 -warnpercent 10", o},
                 readAsIs);
    // -hardfail under the max error with failures present: FAILURE in both.
    o.thresholds.failPercent = 5;
    o.thresholds.hardFail = 0.05;
    expectParity(a, b, {"hardfail", "-warn 0.0015 -fail 0.01 -failpercent 5 -warnpercent 10 -hardfail 0.05", o},
                 readAsIs);
}

TEST_F(IdiffParity, RelativeThresholdsOnHdrValues) {
    Frame ref = smooth(40, 30, 0.5f, 800.0f, 3);
    auto [a, b] = writeExrPair("relative", ref, perturbed(ref, 0.05f, 3));
    CompareOptions o = thresholds(0.001, 0.01);
    o.thresholds.warnRelative = 0.0001;
    o.thresholds.failRelative = 0.001;
    expectParity(a, b,
                 {"relative", "-warn 0.001 -warnrelative 0.0001 -fail 0.01 -failrelative 0.001", o},
                 readAsIs);
}

TEST_F(IdiffParity, NegativeValuesAndTiedMaxima) {
    Frame ref = smooth(16, 16, -2.0f, 2.0f, 4);
    Frame test = ref;
    // Three equal largest differences (exact in binary): idiff names the first in scan order.
    for (auto [x, y, c] : {std::tuple{9, 7, "G"}, std::tuple{3, 7, "B"}, std::tuple{12, 2, "R"}}) {
        test.channel(c)[static_cast<std::size_t>(y) * 16 + x] += 0.5f;
    }
    auto [a, b] = writeExrPair("ties", ref, test);
    expectParity(a, b, {"ties", "", {}}, readAsIs);
}

TEST_F(IdiffParity, EveryChannelOfARenderFrameWhenAskedFor) {
    // idiff compares every channel; a render frame's default is R, G, B, so ask for all,
    // in OpenImageIO's order (R G B A, then the file's sorted order).
    Frame ref(24, 16);
    for (const char* c : {"R", "G", "B", "A", "Z", "primID", "specular.R", "specular.G"}) {
        ref.addChannel(c, 0.25f);
    }
    Frame test = ref;
    test.channel("Z")[37] = 3.0f;
    test.channel("specular.G")[100] = 0.3125f;
    test.channel("R")[5] = 0.375f;
    auto [a, b] = writeExrPair("layers", ref, test);
    CompareOptions o;
    o.channels = {"R", "G", "B", "A", "Z", "primID", "specular.G", "specular.R"};
    Result r = compare(image::readImage(a), image::readImage(b), o);
    EXPECT_EQ(r.channels, o.channels);
    expectParity(a, b, {"layers", "", o}, readAsIs);
}

TEST_F(IdiffParity, IdenticalImages) {
    Frame ref = smooth(8, 8, 0.0f, 1.0f, 5);
    auto [a, b] = writeExrPair("identical", ref, ref);
    expectParity(a, b, {"identical", "", {}}, readAsIs);  // Peak SNR = inf, Max error = 0
}

TEST_F(IdiffParity, PngPairs) {
    Frame ref = smooth(50, 40, 0.0f, 1.0f, 6);
    Frame test = perturbed(ref, 0.02f, 6);
    fs::path a = dir / "ref.png";
    fs::path b = dir / "test.png";
    image::writePng(ref, a);
    image::writePng(test, b);
    expectParity(a, b, {"png", "", {}}, readAsOpenImageIO);
    expectParity(a, b, {"png-thresholds", "-warn 0.004 -fail 0.01", thresholds(0.004, 0.01)},
                 readAsOpenImageIO);
}

// Where idiff 2.4.7 is wrong, it is asserted here, so that the fix stays deliberate.
TEST_F(IdiffParity, IdiffBugsThatCompareDoesNotCopy) {
    Frame ref = smooth(8, 8, 0.0f, 1.0f, 7);

    // NaN in the test: idiff passes; compare fails and counts it.
    Frame nanTest = ref;
    nanTest.channel("G")[10] = std::nanf("");
    auto [a, b] = writeExrPair("nan", ref, nanTest);
    EXPECT_EQ(runCommand("idiff '" + a.string() + "' '" + b.string() + "'").exitCode, 0);
    Result nan = compare(image::readImage(a), image::readImage(b));
    EXPECT_EQ(nan.verdict, Verdict::fail);
    EXPECT_EQ(nan.overall.nonFinitePixels, 1u);

    // Over the warn threshold, under the fail threshold: idiff passes; compare warns.
    Frame small = ref;
    small.channel("R")[3] += 0.01f;
    auto [c, d] = writeExrPair("warn", ref, small);
    EXPECT_EQ(runCommand("idiff -warn 0.001 -fail 0.1 '" + c.string() + "' '" + d.string() + "'").exitCode, 0);
    EXPECT_EQ(compare(image::readImage(c), image::readImage(d), thresholds(0.001, 0.1)).verdict,
              Verdict::warn);

    // -allowfailures overriding -hardfail: idiff passes; compare fails.
    std::string options = "-fail 0.001 -allowfailures 5 -hardfail 0.005 ";
    EXPECT_EQ(runCommand("idiff " + options + "'" + c.string() + "' '" + d.string() + "'").exitCode, 0);
    CompareOptions o = thresholds(1e-6, 0.001);
    o.thresholds.allowFailures = 5;
    o.thresholds.hardFail = 0.005;
    EXPECT_EQ(compare(image::readImage(c), image::readImage(d), o).verdict, Verdict::fail);

    // Different sizes: idiff compares the union padded with black and exits 2; compare
    // refuses (NotComparableError, exit 3 in cli/).
    auto [e, f] = writeExrPair("size", ref, smooth(9, 8, 0.0f, 1.0f, 7));
    EXPECT_EQ(runCommand("idiff '" + e.string() + "' '" + f.string() + "'").exitCode, 2);
    EXPECT_THROW(compare(image::readImage(e), image::readImage(f)), NotComparableError);
}

// README.md, "compare and idiff": the table of where compare's exit codes differ from
// idiff's is measured, every row with both tools on the images it names, so that the
// README cannot drift from either.
struct TableRow {
    std::string reference, test;  // image names
    std::string options;          // as idiff spells them
    int idiff = -1, shadecheck = -1;
};

std::vector<TableRow> readmeTable() {
    std::ifstream in(std::string(SHADECHECK_SOURCE_DIR) + "/README.md");
    std::vector<TableRow> rows;
    std::string line;
    bool inTable = false;
    static const std::regex row(R"(^\| `([a-z-]+)` `([a-z-]+)` \| (?:`([^`]*)`)? *\| (\d) \| (\d) \|)");
    std::smatch m;
    while (std::getline(in, line)) {
        if (line.starts_with("| images | options | idiff | shadecheck | why |")) inTable = true;
        if (!inTable) continue;
        if (!line.starts_with("|")) break;
        if (std::regex_search(line, m, row)) rows.push_back({m[1], m[2], m[3], std::stoi(m[4]), std::stoi(m[5])});
    }
    return rows;
}

TEST_F(IdiffParity, TheReadmeTableOfDifferencesIsMeasured) {
    auto grey = [](int w, int h) {
        Frame f(w, h);
        for (const char* c : {"R", "G", "B"}) f.addChannel(c, 0.5f);
        return f;
    };
    std::map<std::string, Frame> images;
    images.emplace("grey", grey(10, 10));
    Frame oneOff = grey(10, 10);
    oneOff.channel("R")[0] = 0.51f;
    images.emplace("one-off", oneOff);
    Frame fifthOff = grey(10, 10);
    for (int i = 0; i < 20; ++i) fifthOff.channel("R")[i] = 0.51f;
    images.emplace("fifth-off", fifthOff);
    Frame oneFar = grey(10, 10);
    oneFar.channel("R")[0] = 1.0f;
    images.emplace("one-far", oneFar);
    Frame nan = grey(10, 10);
    nan.channel("R")[0] = std::nanf("");
    images.emplace("nan", nan);
    images.emplace("small", grey(8, 8));
    Frame luma(10, 10);
    luma.addChannel("Y", 0.5f);
    images.emplace("luma", luma);
    Frame rgba = grey(10, 10);
    rgba.addChannel("A", 1.0f);
    images.emplace("rgba", rgba);
    for (const auto& [name, frame] : images) image::writeExr(frame, dir / (name + ".exr"));

    const std::vector<TableRow> rows = readmeTable();
    ASSERT_GE(rows.size(), 11u) << "the README's table was not found or lost rows";
    for (const TableRow& r : rows) {
        SCOPED_TRACE(r.reference + " " + r.test + " " + r.options);
        ASSERT_TRUE(images.count(r.reference) && images.count(r.test)) << "an image the test does not make";
        const std::string files = " '" + (dir / (r.reference + ".exr")).string() + "' '" +
                                  (dir / (r.test + ".exr")).string() + "'";
        // shadecheck spells idiff's options with two dashes.
        const std::string options = std::regex_replace(r.options, std::regex("(^| )-([a-z])"), "$1--$2");
        EXPECT_EQ(runCommand("idiff " + r.options + files).exitCode, r.idiff);
        EXPECT_EQ(runCommand(std::string(SHADECHECK_BINARY) + " compare " + options + files).exitCode, r.shadecheck);
        EXPECT_NE(r.idiff, r.shadecheck) << "a row of differences where both agree";
    }
}

}  // namespace
}  // namespace shadecheck::compare
