// Tests of the HTML report (report/html_report.h): the encodings the page decodes
// (half floats, delta-coded byte planes, zlib, base64), the page's data decoded back
// as the page's script decodes it, self-containment, and escaping.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <zlib.h>

#include "compare/compare.h"
#include "compare/suite.h"
#include "image/aov.h"
#include "report/heat_scale.h"
#include "report/html_report.h"

namespace shadecheck::report {
namespace {

using namespace shadecheck::compare;  // the comparisons these writers draw

using namespace html_detail;
using image::Frame;
using nlohmann::json;

// --- half floats --------------------------------------------------------------------

TEST(HalfFloat, ExactValuesKeepTheirBits) {
    EXPECT_EQ(0x0000u, halfBits(0.0f));
    EXPECT_EQ(0x8000u, halfBits(-0.0f));
    EXPECT_EQ(0x3c00u, halfBits(1.0f));
    EXPECT_EQ(0xc000u, halfBits(-2.0f));
    EXPECT_EQ(0x3555u, halfBits(0x1.554p-2f));  // 0.333251953125
    EXPECT_EQ(0x7bffu, halfBits(65504.0f));     // the largest half
    EXPECT_EQ(0x0400u, halfBits(0x1p-14f));     // the smallest normal
    EXPECT_EQ(0x0001u, halfBits(0x1p-24f));     // the smallest subnormal
    EXPECT_EQ(0x03ffu, halfBits(0x3ffp-24f));   // the largest subnormal
    EXPECT_EQ(0x7c00u, halfBits(std::numeric_limits<float>::infinity()));
    EXPECT_EQ(0xfc00u, halfBits(-std::numeric_limits<float>::infinity()));
}

TEST(HalfFloat, EveryHalfRoundTrips) {
    for (std::uint32_t h = 0; h < 65536; ++h) {
        const auto bits = static_cast<std::uint16_t>(h);
        const float v = halfValue(bits);
        if (std::isnan(v)) {
            EXPECT_TRUE(std::isnan(halfValue(halfBits(v)))) << std::hex << h;
            continue;
        }
        ASSERT_EQ(bits, halfBits(v)) << std::hex << h << " = " << v;
    }
}

TEST(HalfFloat, RoundsToNearestTiesToEven) {
    // Between 1 (0x3c00) and its successor 1 + 2^-10: halfway ties go to the even one.
    EXPECT_EQ(0x3c00u, halfBits(1.0f + 0x1p-11f));
    EXPECT_EQ(0x3c02u, halfBits(1.0f + 3 * 0x1p-11f));
    EXPECT_EQ(0x3c01u, halfBits(1.0f + 0x1p-11f + 0x1p-20f));
    EXPECT_EQ(0x3c00u, halfBits(1.0f + 0x1p-11f - 0x1p-20f));
    // A carry out of the significand goes into the exponent: just under 2 rounds to 2.
    EXPECT_EQ(0x4000u, halfBits(2.0f - 0x1p-13f));
    // Subnormals: ties to even in units of 2^-24.
    EXPECT_EQ(0x0000u, halfBits(0x1p-25f));
    EXPECT_EQ(0x0002u, halfBits(3 * 0x1p-25f));
    EXPECT_EQ(0x0001u, halfBits(0x1p-25f + 0x1p-30f));
    EXPECT_EQ(0x0000u, halfBits(1e-30f));
    // The largest subnormal rounds up into the smallest normal.
    EXPECT_EQ(0x0400u, halfBits(0x3ffp-24f + 0x1p-25f));
    // Overflow: from 65520 (65504 + half an ulp) up, infinity; below it, 65504.
    EXPECT_EQ(0x7bffu, halfBits(65519.996f));
    EXPECT_EQ(0x7c00u, halfBits(65520.0f));
    EXPECT_EQ(0xfc00u, halfBits(-1e10f));
}

TEST(HalfFloat, NanStaysNan) {
    const std::uint16_t bits = halfBits(std::numeric_limits<float>::quiet_NaN());
    EXPECT_EQ(0x7c00u, bits & 0x7c00u);
    EXPECT_NE(0u, bits & 0x03ffu);
    EXPECT_TRUE(std::isnan(halfValue(bits)));
}

TEST(HalfFloat, NearestOfNeighbours) {
    // For values across the range, no other half is nearer than the one chosen.
    for (float v = 1e-7f; v < 60000.0f; v *= 1.0137f) {
        const std::uint16_t h = halfBits(v);
        const double error = std::abs(static_cast<double>(halfValue(h)) - v);
        for (int d : {-1, 1}) {
            const auto neighbour = static_cast<std::uint16_t>(h + d);
            if (std::isinf(halfValue(neighbour))) continue;
            EXPECT_LE(error, std::abs(static_cast<double>(halfValue(neighbour)) - v)) << v;
        }
    }
}

// --- planes, base64, zlib -----------------------------------------------------------

TEST(HalfPlanes, DeltaCodedAlongRowsLowBytesThenHighBytes) {
    const std::vector<std::vector<std::uint16_t>> planes{{0x0102, 0x0105, 0x0100, 0x3c00, 0x3c00, 0x0001}};
    const std::vector<std::uint8_t> packed = packHalfPlanes(3, 2, planes);
    // Row 0: 0x0102, +3, -5 (0xfffb); row 1 starts from 0 again: 0x3c00, 0, 0xc401.
    const std::vector<std::uint8_t> expected{0x02, 0x03, 0xfb, 0x00, 0x00, 0x01,   // low bytes
                                             0x01, 0x00, 0xff, 0x3c, 0x00, 0xc4};  // high bytes
    EXPECT_EQ(expected, packed);
    EXPECT_THROW(packHalfPlanes(4, 2, planes), std::invalid_argument);
}

TEST(Base64, Rfc4648Vectors) {
    auto b = [](std::string text) {
        return base64(std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
    };
    EXPECT_EQ("", b(""));
    EXPECT_EQ("Zg==", b("f"));
    EXPECT_EQ("Zm8=", b("fo"));
    EXPECT_EQ("Zm9v", b("foo"));
    EXPECT_EQ("Zm9vYg==", b("foob"));
    EXPECT_EQ("Zm9vYmE=", b("fooba"));
    EXPECT_EQ("Zm9vYmFy", b("foobar"));
    const std::vector<std::uint8_t> high{0xff, 0xfe, 0x00};
    EXPECT_EQ("//4A", base64(high));
}

std::vector<std::uint8_t> fromBase64(const std::string& text) {
    std::vector<std::uint8_t> out;
    std::uint32_t group = 0;
    int bits = 0;
    for (char c : text) {
        int v = c >= 'A' && c <= 'Z' ? c - 'A' : c >= 'a' && c <= 'z' ? c - 'a' + 26 : c >= '0' && c <= '9' ? c - '0' + 52
              : c == '+' ? 62 : c == '/' ? 63 : -1;
        if (v < 0) continue;  // padding
        group = (group << 6) | static_cast<std::uint32_t>(v);
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            out.push_back(static_cast<std::uint8_t>((group >> bits) & 0xffu));
        }
    }
    return out;
}

std::vector<std::uint8_t> inflate(const std::vector<std::uint8_t>& stream, std::size_t size) {
    std::vector<std::uint8_t> out(size + 1);
    uLongf length = static_cast<uLongf>(out.size());
    EXPECT_EQ(Z_OK, uncompress(out.data(), &length, stream.data(), static_cast<uLong>(stream.size())));
    out.resize(length);
    return out;
}

TEST(Zlib, StreamInflatesToTheInput) {
    std::vector<std::uint8_t> bytes(10000);
    for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<std::uint8_t>((i * i) % 251);
    const std::vector<std::uint8_t> stream = zlibCompress(bytes);
    EXPECT_EQ(0x78, stream.at(0));  // a zlib header (RFC 1950), not raw deflate or gzip
    EXPECT_EQ(bytes, inflate(stream, bytes.size()));
}

// --- the page -----------------------------------------------------------------------

constexpr int width = 12;
constexpr int height = 8;

// A render-like frame: a square object covering the middle, shaded with a gradient, a
// specular spot in the reference only (so that the test misses a highlight).
Frame render(bool withHighlight, float shift) {
    Frame f = image::aov::makeRenderFrame(width, height);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * width + x;
            if (x < 1 || x > 10 || y < 1 || y > 6) continue;
            const float ambient = 0.1f, diffuse = 0.05f * x + shift;
            const bool spot = withHighlight && x >= 4 && x <= 7 && y >= 2 && y <= 5;
            const float specular = spot ? 0.9f : 0.0f;
            f.channel("A")[i] = 1.0f;
            f.channel("objectID")[i] = 0.0f;
            f.channel("primID")[i] = 0.0f;
            for (int c = 0; c < 3; ++c) {
                f.channel(image::aov::ambient[c])[i] = ambient;
                f.channel(image::aov::diffuse[c])[i] = diffuse;
                f.channel(image::aov::specular[c])[i] = specular;
                f.channel(image::aov::color[c])[i] = ambient + diffuse + specular;
            }
        }
    }
    return f;
}

SuiteCase caseOf(const std::string& suite, const std::string& name, const Frame& reference, const Frame& test) {
    SuiteCase c;
    c.suite = suite;
    c.name = name;
    c.comparisons.push_back({"model", "trace exact", "raster " + name, compare::compare(reference, test, {})});
    Gate gate = parseGate("model.missed_highlight.count == 0");
    applyGates(c, std::vector<Gate>{gate});
    c.notes.push_back("a note");
    c.timingsMs.emplace_back("raster", 1.5);
    return c;
}

std::string between(const std::string& text, const std::string& open, const std::string& close) {
    const std::size_t start = text.find(open);
    if (start == std::string::npos) return {};
    const std::size_t end = text.find(close, start + open.size());
    return text.substr(start + open.size(), end - start - open.size());
}

json pageData(const std::string& page) {
    return json::parse(between(page, "<script type=\"application/json\" id=\"report-data\">", "</script>"));
}

std::string blobText(const std::string& page, std::size_t id) {
    return between(page, "<script type=\"application/octet-stream\" id=\"blob-" + std::to_string(id) + "\">", "</script>");
}

// The page script's decoding, in C++: inflate, per half plane undo the row deltas, then
// add back the predictions: the base blob's plane ("reference"), the half of the terms'
// float sum for a color plane ("terms"); the checksum must match.
std::vector<std::vector<std::uint16_t>> decodePlanes(const std::string& page, const json& blobs, std::size_t id) {
    const json& description = blobs[id];
    const std::size_t n = description["width"].get<std::size_t>() * description["height"].get<std::size_t>();
    const std::size_t w = description["width"].get<std::size_t>();
    std::size_t expected = 0;
    for (const json& p : description["planes"]) expected += p["type"] == "half" ? 2 * n : n;
    const std::vector<std::uint8_t> raw = inflate(fromBase64(blobText(page, id)), expected);
    EXPECT_EQ(expected, raw.size());
    std::vector<std::vector<std::uint16_t>> planes;
    std::map<std::string, std::size_t> index;
    std::size_t at = 0;
    for (const json& p : description["planes"]) {
        std::vector<std::uint16_t> plane(n);
        if (p["type"] == "half") {
            for (std::size_t row = 0; row < n; row += w) {
                std::uint16_t h = 0;
                for (std::size_t i = row; i < row + w; ++i) {
                    h = static_cast<std::uint16_t>(h + raw[at + i] + (raw[at + n + i] << 8));
                    plane[i] = h;
                }
            }
            at += 2 * n;
        } else {
            for (std::size_t i = 0; i < n; ++i) plane[i] = raw[at + i];
            at += n;
        }
        index[p["name"]] = planes.size();
        planes.push_back(std::move(plane));
    }
    const json& list = description["planes"];
    for (std::size_t k = 0; k < list.size(); ++k) {
        if (list[k].value("predictor", "") != "reference") continue;
        const std::size_t base = description["base"].get<std::size_t>();
        const auto basePlanes = decodePlanes(page, blobs, base);
        for (std::size_t b = 0; b < basePlanes.size(); ++b) {
            if (blobs[base]["planes"][b]["name"] != list[k]["name"]) continue;
            for (std::size_t i = 0; i < n; ++i) planes[k][i] = static_cast<std::uint16_t>(planes[k][i] + basePlanes[b][i]);
        }
    }
    for (std::size_t k = 0; k < list.size(); ++k) {
        if (list[k].value("predictor", "") != "terms") continue;
        const std::string c = list[k]["name"];
        const auto& a = planes[index.at("ambient." + c)];
        const auto& d = planes[index.at("diffuse." + c)];
        const auto& s = planes[index.at("specular." + c)];
        for (std::size_t i = 0; i < n; ++i) {
            const float sum = (halfValue(a[i]) + halfValue(d[i])) + halfValue(s[i]);
            planes[k][i] = static_cast<std::uint16_t>(planes[k][i] + (std::isnan(sum) ? 0x7e00 : halfBits(sum)));
        }
    }
    std::uint32_t sum = 0;
    for (std::size_t k = 0; k < list.size(); ++k) {
        if (list[k]["type"] != "half") continue;
        for (std::uint16_t h : planes[k]) sum += h;
    }
    if (description.contains("sum")) {
        EXPECT_EQ(description["sum"].get<std::uint32_t>(), sum) << "blob " << id;
    }
    return planes;
}

TEST(HtmlReport, FramesDecodeToTheirHalfValues) {
    const Frame reference = render(true, 0.0f), test = render(false, 0.01f);
    HtmlReport report("a title");
    report.addCase(caseOf("s.scene", "gouraud", reference, test), reference, test);
    const std::string page = report.html();
    const json data = pageData(page);
    ASSERT_EQ(1u, data["cases"].size());
    const json& frames = data["cases"][0]["frames"];
    EXPECT_EQ(width, frames["width"]);
    EXPECT_EQ("raster gouraud", frames["testName"]);
    EXPECT_EQ("trace exact", frames["referenceName"]);
    for (const auto& [key, frame] : {std::pair{"test", &test}, std::pair{"reference", &reference}}) {
        const std::size_t id = frames[key].get<std::size_t>();
        const json& description = data["blobs"][id];
        ASSERT_EQ("planes", description["encoding"]);
        const auto planes = decodePlanes(page, data["blobs"], id);
        ASSERT_EQ(12u, planes.size()) << "R G B and the three terms";
        for (std::size_t p = 0; p < planes.size(); ++p) {
            const std::string name = description["planes"][p]["name"];
            std::span<const float> values = frame->channel(name);
            for (std::size_t i = 0; i < values.size(); ++i) {
                ASSERT_EQ(halfBits(values[i]), planes[p][i]) << key << " " << name << " pixel " << i;
            }
        }
    }
    // The error plane is max |test - reference| over R, G, B; the class plane follows.
    const std::size_t errorId = frames["error"].get<std::size_t>();
    const auto error = decodePlanes(page, data["blobs"], errorId);
    ASSERT_EQ(2u, error.size());
    const std::size_t spot = 3 * width + 5, plain = 6 * width + 2, outside = 0;
    EXPECT_NEAR(0.89, halfValue(error[0][spot]), 1e-3);
    EXPECT_NEAR(0.01, halfValue(error[0][plain]), 1e-5);
    EXPECT_EQ(0.0f, halfValue(error[0][outside]));
    EXPECT_EQ(static_cast<std::uint16_t>(PixelClass::interior), error[1][spot]);
    EXPECT_EQ(static_cast<std::uint16_t>(PixelClass::background), error[1][outside]) << "no surface at the corner";
}

TEST(HtmlReport, ATestCloseToItsReferenceIsStoredAsItsDifference) {
    const Frame reference = render(true, 0.0f);
    Frame test = render(true, 0.0f);
    test.channel("R")[3 * width + 5] += 1e-3f;  // one pixel off, as Phong is from trace exact
    HtmlReport report("t");
    report.addCase(caseOf("s.scene", "phong", reference, test), reference, test);
    const std::string page = report.html();
    const json data = pageData(page);
    const json& frames = data["cases"][0]["frames"];
    const std::size_t id = frames["test"].get<std::size_t>();
    const json& description = data["blobs"][id];
    EXPECT_EQ(frames["reference"], description["base"]);
    const auto planes = decodePlanes(page, data["blobs"], id);
    for (std::size_t p = 0; p < planes.size(); ++p) {
        const std::string name = description["planes"][p]["name"];
        EXPECT_NE("", description["planes"][p].value("predictor", "")) << name << ": coded against the reference or its terms";
        std::span<const float> values = test.channel(name);
        for (std::size_t i = 0; i < values.size(); ++i) ASSERT_EQ(halfBits(values[i]), planes[p][i]) << name << " " << i;
    }
    // The reference itself is coded without a base.
    EXPECT_FALSE(data["blobs"][frames["reference"].get<std::size_t>()].contains("base"));
}

// Terms that are noise, and the color their sum: each color plane is stored as its
// difference from the half of the terms' sum (nearly all 0), and decodes to its halves.
TEST(HtmlReport, AColorIsStoredAsItsDifferenceFromItsTermsSum) {
    constexpr int side = 64;
    Frame frame = image::aov::makeRenderFrame(side, side);
    std::uint32_t state = 17;
    const auto next = [&state] {
        state = state * 1664525u + 1013904223u;
        return static_cast<float>(state >> 8) / 16777216.0f;
    };
    for (std::size_t i = 0; i < frame.pixelCount(); ++i) {
        frame.channel("A")[i] = 1.0f;
        for (std::size_t c = 0; c < 3; ++c) {
            const float a = 0.1f * next(), d = 0.6f * next(), sp = next() * next();
            frame.channel(image::aov::ambient[c])[i] = a;
            frame.channel(image::aov::diffuse[c])[i] = d;
            frame.channel(image::aov::specular[c])[i] = sp;
            frame.channel(image::aov::color[c])[i] = a + d + sp;
        }
    }
    frame.channel("R")[5] = std::numeric_limits<float>::quiet_NaN();  // a NaN decodes as NaN
    HtmlReport report("t");
    report.addCase(caseOf("s.scene", "phong", frame, frame), frame, frame);
    const std::string page = report.html();
    const json data = pageData(page);
    const std::size_t id = data["cases"][0]["frames"]["reference"].get<std::size_t>();
    const json& description = data["blobs"][id];
    const auto planes = decodePlanes(page, data["blobs"], id);
    for (std::size_t p = 0; p < planes.size(); ++p) {
        const std::string name = description["planes"][p]["name"];
        EXPECT_EQ(p < 3 ? "terms" : "", description["planes"][p].value("predictor", "")) << name;
        std::span<const float> values = frame.channel(name);
        for (std::size_t i = 0; i < values.size(); ++i) ASSERT_EQ(halfBits(values[i]), planes[p][i]) << name << " " << i;
    }
}

TEST(HtmlReport, OpensOnTheCaseThatTeachesMost) {
    // Case 0 misses nothing; case 1 misses the highlight and steps in color across a
    // primitive boundary (flat shading: two kinds of region); case 2 misses the same
    // highlight alone; case 3 was not run: the page opens on case 2.
    const Frame reference = render(true, 0.0f), same = render(true, 0.0f), missed = render(false, 0.0f);
    Frame faceted = render(false, 0.0f);
    for (int y = 1; y <= 6; ++y) {
        for (int x = 6; x <= 10; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * width + x;
            faceted.channel("primID")[i] = 1.0f;
            for (std::string_view c : image::aov::color) faceted.channel(c)[i] += 0.2f;
        }
    }
    HtmlReport report("t");
    report.addCase(caseOf("s.scene", "phong", reference, same), reference, same);
    const SuiteCase flat = caseOf("s.scene", "flat", reference, faceted);
    ASSERT_EQ(1u, flat.comparisons[0].result.artifacts->faceting.count());
    ASSERT_EQ(1u, flat.comparisons[0].result.artifacts->missedHighlight.count());
    report.addCase(flat, reference, faceted);
    report.addCase(caseOf("s.scene", "gouraud", reference, missed), reference, missed);
    SuiteCase notRun;
    notRun.suite = "other.scene";
    notRun.name = "flat";
    report.addCase(notRun);
    EXPECT_EQ(2, pageData(report.html())["firstCase"]);
    HtmlReport plain("t");
    plain.addCase(caseOf("s.scene", "phong", reference, same), reference, same);
    EXPECT_EQ(0, pageData(plain.html())["firstCase"]) << "nothing to teach: the first case";
}

// In a run that fails, the failure is shown first, before any lesson: a failing case,
// else a warned one.
TEST(HtmlReport, OpensOnAFailingCaseBeforeALesson) {
    const Frame reference = render(true, 0.0f), same = render(true, 0.0f), missed = render(false, 0.0f);
    const auto withGate = [](SuiteCase c, compare::Verdict verdict) {
        c.gates.clear();
        compare::GateOutcome outcome;
        outcome.verdict = verdict;
        outcome.text = "a gate";
        c.gates.push_back(outcome);
        return c;
    };
    // A missed highlight in a case that passes, and two cases without a region.
    const SuiteCase lesson = withGate(caseOf("s.scene", "gouraud", reference, missed), compare::Verdict::pass);
    ASSERT_EQ(1u, lesson.comparisons[0].result.artifacts->missedHighlight.count());
    const SuiteCase plain = caseOf("s.scene", "phong", reference, same);
    HtmlReport report("t");
    report.addCase(lesson, reference, missed);
    report.addCase(withGate(plain, compare::Verdict::warn), reference, same);
    report.addCase(withGate(plain, compare::Verdict::fail), reference, same);
    EXPECT_EQ(2, pageData(report.html())["firstCase"]);
    HtmlReport warned("t");
    warned.addCase(lesson, reference, missed);
    warned.addCase(withGate(plain, compare::Verdict::warn), reference, same);
    EXPECT_EQ(1, pageData(warned.html())["firstCase"]);
    HtmlReport passed("t");
    passed.addCase(withGate(plain, compare::Verdict::pass), reference, same);
    passed.addCase(lesson, reference, missed);
    EXPECT_EQ(1, pageData(passed.html())["firstCase"]) << "all pass: the lesson";
}

TEST(HtmlReport, CaseCarriesRegionsGatesStatisticsAndHeatMap) {
    const Frame reference = render(true, 0.0f), test = render(false, 0.0f);
    HtmlReport report("t");
    report.addCase(caseOf("s.scene", "gouraud", reference, test), reference, test);
    const std::string page = report.html();
    const json data = pageData(page);
    const json& c = data["cases"][0];
    EXPECT_EQ("fail", c["verdict"]) << "the missed highlight breaches the gate";
    EXPECT_EQ("fail", data["verdict"]);
    EXPECT_EQ(1, data["counts"]["fail"]);
    ASSERT_EQ(1u, c["gates"].size());
    EXPECT_EQ("fail", c["gates"][0]["verdict"]);
    ASSERT_GE(c["frames"]["regions"].size(), 1u);
    const json& region = c["frames"]["regions"][0];
    EXPECT_EQ("missed", region["kind"]);
    EXPECT_EQ("M1", region["label"]);
    EXPECT_EQ(json::array({4, 2, 7, 5}), region["box"]);
    EXPECT_EQ(16, region["pixels"]);
    const json& rows = c["comparisons"][0]["rows"];
    EXPECT_EQ("overall", rows[0][0]);
    EXPECT_EQ("interior", rows[1][0]);
    EXPECT_EQ(1, c["comparisons"][0]["artifacts"]["missed"]["count"]);
    // The heat map: drawn by the page from the error plane, its scale and the heat
    // colors (the C++ heat map's table); a PNG only for frames without pixel classes.
    const json& heat = c["frames"]["heatmap"];
    EXPECT_FALSE(heat.contains("blob"));
    EXPECT_EQ(1.0, heat["maxError"]);
    EXPECT_EQ(1e-4, heat["minError"]);
    ASSERT_EQ(static_cast<std::size_t>(heatmapColorSteps + 1), data["palette"]["heat"].size());
    EXPECT_EQ(data["palette"]["heat"][512], data["palette"]["gradient"][8]) << "colormap(0.5) both ways";
    EXPECT_EQ(data["palette"]["missed"], "#00ffff");
}

// Frames without ids have no pixel classes: the heat map comes as a PNG of the frame's
// size, the heat area alone (report/heatmap.h, renderHeatArea).
TEST(HtmlReport, WithoutPixelClassesTheHeatMapIsAPng) {
    Frame reference(width, height), test(width, height);
    for (const char* c : {"R", "G", "B"}) {
        reference.addChannel(c, 0.5f);
        test.addChannel(c, 0.25f);
    }
    SuiteCase c;
    c.suite = "s.scene";
    c.name = "images";
    c.comparisons.push_back({"model", "a.exr", "b.exr", compare::compare(reference, test, {})});
    HtmlReport report("t");
    report.addCase(c, reference, test);
    const std::string page = report.html();
    const json data = pageData(page);
    const json& heat = data["cases"][0]["frames"]["heatmap"];
    ASSERT_TRUE(heat.contains("blob"));
    const std::vector<std::uint8_t> png = fromBase64(blobText(page, heat["blob"].get<std::size_t>()));
    ASSERT_GT(png.size(), 24u);
    EXPECT_EQ(0, std::memcmp(png.data(), "\x89PNG", 4));
    EXPECT_EQ(width, png[19]);
    EXPECT_EQ(height, png[23]);
}

TEST(HtmlReport, ARepeatedReferenceIsStoredOnce) {
    const Frame reference = render(true, 0.0f), flat = render(false, 0.02f), phong = render(true, 0.001f);
    HtmlReport report("t");
    report.addCase(caseOf("s.scene", "flat", reference, flat), reference, flat);
    report.addCase(caseOf("s.scene", "phong", reference, phong), reference, phong);
    const json data = pageData(report.html());
    const json& a = data["cases"][0]["frames"];
    const json& b = data["cases"][1]["frames"];
    EXPECT_EQ(a["reference"], b["reference"]);
    EXPECT_NE(a["test"], b["test"]);
    ASSERT_EQ(1u, data["suites"].size());
    EXPECT_EQ(json::array({0, 1}), data["suites"][0]["cases"]);
}

TEST(HtmlReport, SelfContained) {
    const Frame reference = render(true, 0.0f), test = render(false, 0.0f);
    HtmlReport report("t");
    report.addCase(caseOf("s.scene", "gouraud", reference, test), reference, test);
    report.addFigure("s.scene", "a plot", "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"10\" height=\"10\"></svg>");
    const std::string page = report.html();
    EXPECT_TRUE(page.starts_with("<!DOCTYPE html>"));
    for (const char* external : {"src=\"http", "href=\"http", "src='http", "<link", "@import", "url(", "fetch(",
                                 "XMLHttpRequest", "<script src"}) {
        EXPECT_EQ(std::string::npos, page.find(external)) << external;
    }
    EXPECT_EQ(std::string::npos, page.find("@@")) << "a template token left unfilled";
    EXPECT_NE(std::string::npos, page.find("DecompressionStream"));
    EXPECT_NE(std::string::npos, page.find("image-rendering: pixelated"));
}

TEST(HtmlReport, TextIsEscapedWhereverItLands) {
    // A suite name that would end the data's <script> element, a title with markup and
    // with a template token in it.
    const std::string suite = "evil</script><script>alert(1)</script>.scene";
    const Frame reference = render(true, 0.0f), test = render(false, 0.0f);
    HtmlReport report("<b>@@DATA@@</b>");
    report.addCase(caseOf(suite, "gouraud", reference, test), reference, test);
    const std::string page = report.html();
    EXPECT_NE(std::string::npos, page.find("<title>&lt;b&gt;@@DATA@@&lt;/b&gt;</title>"));
    EXPECT_EQ(std::string::npos, page.find("<script>alert"));
    EXPECT_EQ(std::string::npos, page.find("evil</script>"));
    const json data = pageData(page);
    EXPECT_EQ(suite, data["cases"][0]["suite"]);
    EXPECT_EQ("<b>@@DATA@@</b>", data["title"]);
}

TEST(HtmlReport, AnimationsKeepTheirFramesInOrder) {
    Frame a = render(true, 0.0f), b = render(false, 0.0f);
    HtmlReport report("t");
    SuiteCase c;
    c.suite = "s.scene";
    c.name = "phong";
    report.addCase(c);
    const std::size_t animation =
        report.addAnimation("s.scene", "orbit", "a caption", {{"gouraud", ""}, {"phong specular", "specular"}});
    const Frame* first[] = {&a, &b};
    const Frame* second[] = {&b, &a};
    report.addAnimationFrame(animation, first, "frame one");
    report.addAnimationFrame(animation, second, "frame two");
    const json data = pageData(report.html());
    const json& anim = data["suites"][0]["animations"][0];
    EXPECT_EQ("orbit", anim["title"]);
    EXPECT_EQ(json::array({"gouraud", "phong specular"}), anim["tracks"]);
    EXPECT_EQ(width, anim["width"]);
    EXPECT_EQ(height, anim["height"]);
    ASSERT_EQ(2u, anim["frames"].size());
    // Track 0 draws the color, track 1 the specular layer (b's is black, a's has the
    // spot); a frame repeated is stored as the same pictures.
    EXPECT_NE(anim["frames"][0][0], anim["frames"][1][0]);
    EXPECT_NE(anim["frames"][0][0], anim["frames"][0][1]);
    EXPECT_NE(anim["frames"][0][1], anim["frames"][1][1]);
    report.addAnimationFrame(animation, first, "frame three");
    const json again = pageData(report.html())["suites"][0]["animations"][0]["frames"];
    EXPECT_EQ(again[0], again[2]);
    EXPECT_EQ(json::array({"frame one", "frame two"}), anim["captions"]);
    EXPECT_EQ(nullptr, data["cases"][0]["frames"]);
    const Frame* one[] = {&a};
    EXPECT_THROW(report.addAnimationFrame(animation, one, ""), std::invalid_argument);
    EXPECT_THROW(report.addAnimationFrame(animation + 1, first, ""), std::invalid_argument);
    EXPECT_THROW(report.addAnimation("s.scene", "none", "", {}), std::invalid_argument);
    const Frame other = image::aov::makeRenderFrame(width + 1, height);
    const Frame* wrongSize[] = {&a, &other};
    EXPECT_THROW(report.addAnimationFrame(animation, wrongSize, ""), std::invalid_argument);
    EXPECT_THROW(report.setAnimationCrop(animation, 0, 0, 3, 3), std::invalid_argument) << "after its frames";
    Frame bare(width, height);
    for (const char* c : {"R", "G", "B"}) bare.addChannel(c);
    const Frame* noSpecular[] = {&a, &bare};
    EXPECT_THROW(report.addAnimationFrame(animation, noSpecular, ""), std::invalid_argument);
}

TEST(HtmlReport, AnAnimationKeepsItsCropOnly) {
    const Frame a = render(true, 0.0f);
    HtmlReport report("t");
    const std::size_t animation = report.addAnimation("s.scene", "orbit", "", {{"specular", "specular"}});
    report.setAnimationCrop(animation, 4, 2, 7, 5);  // the spot
    const Frame* pictures[] = {&a};
    report.addAnimationFrame(animation, pictures, "");
    const std::string page = report.html();
    const json data = pageData(page);
    const json& anim = data["suites"][0]["animations"][0];
    EXPECT_EQ(4, anim["width"]);
    EXPECT_EQ(4, anim["height"]);
    EXPECT_EQ(json::array({4, 2, 7, 5}), anim["crop"]);
    // The stored picture is the crop: a PNG 4 x 4 (its IHDR's width and height).
    const std::vector<std::uint8_t> png = fromBase64(blobText(page, anim["frames"][0][0].get<std::size_t>()));
    ASSERT_GT(png.size(), 24u);
    EXPECT_EQ(4, png[19]);
    EXPECT_EQ(4, png[23]);
    const std::size_t outside = report.addAnimation("s.scene", "too far", "", {{"color", ""}});
    report.setAnimationCrop(outside, 0, 0, width, height - 1);
    EXPECT_THROW(report.addAnimationFrame(outside, pictures, ""), std::invalid_argument);
    EXPECT_THROW(report.setAnimationCrop(outside, 3, 0, 2, 1), std::invalid_argument);
}

TEST(HtmlReport, RefusesWhatItCannotDraw) {
    const Frame reference = render(true, 0.0f), test = render(false, 0.0f);
    HtmlReport report("t");
    const SuiteCase c = caseOf("s.scene", "gouraud", reference, test);
    EXPECT_THROW(report.addCase(c, reference, test, "implementation"), std::invalid_argument);
    const Frame small = image::aov::makeRenderFrame(4, 4);
    EXPECT_THROW(report.addCase(c, small, small), std::invalid_argument);
    EXPECT_THROW(report.addFigure("s.scene", "x", "<?xml version=\"1.0\"?><svg/>"), std::invalid_argument);
    EXPECT_EQ(0u, report.caseCount());
}

}  // namespace
}  // namespace shadecheck::report
