// A gated run (suite.h) as one self-contained HTML page for a browser, offline: per case
// the two compared frames and their heat map, with pixel values under the cursor.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <array>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "compare/suite.h"
#include "image/frame.h"
#include "image/provenance.h"

namespace shadecheck::report {

// The page (report/assets/report.html, .css, .js, embedded at build time) holds
// everything it shows: pictures as base64 PNG, per-pixel values as zlib-compressed
// IEEE half floats (decoded by the page with the browser's DecompressionStream), SVG
// figures inline. No network, no external script, style sheet or font: it works from
// disk (file://). For each case it draws one of its comparisons (`shown`, default
// "model"): test and reference side by side, a control that swaps or flickers them in
// place, the heat map of renderHeatmap (heatmap.h) beside them, pixel zoom
// (nearest-neighbour) shared by the three, the values of both frames and of their
// terms (ambient, diffuse, specular) under the cursor, the artifact regions outlined
// and listed, the statistics of every comparison and the gates with their verdicts.
// Each suite (verify: one scene) can carry SVG figures and animations.
//
// Encoded size per case of W x H pixels: each frame's R, G, B and present terms as
// half floats (2 bytes each), the error and pixel class planes, the heat map's PNG (one
// pixel per frame pixel: the page draws outlines, labels and legend itself); planes are
// delta-coded along rows and split into low and high bytes before zlib, so that smooth
// shading and empty background cost little, and a test plane close to the reference's
// is stored as its difference from it. A frame repeated across cases (verify's trace
// exact, the reference of every mode) is stored once. The page opens on the case that
// teaches most (lessonOf).
// One track of an animation: its pictures are drawn from a layer's R, G, B channels
// ("" for the color itself, "specular" for specular.R/G/B, ...).
struct AnimationTrack {
    std::string name;
    std::string layer;
    // Stored as JPEG (quality animationJpegQuality) instead of PNG: a third of the bytes
    // for renders that are only looked at; PNG keeps sharp, mostly black pictures (a
    // specular term alone) exact and as small.
    bool jpeg = false;
};
inline constexpr int animationJpegQuality = 75;

class HtmlReport {
public:
    explicit HtmlReport(std::string title);

    // Adds a case with the frames its comparison `shown` measured. They are encoded at
    // once, so they need not outlive the call. withEffects, when given, is the frame
    // with the effects its reference leaves out (the case's comparison "effects" names
    // it): shown as a picture beside them, with a line on what they change. Throws
    // std::invalid_argument when the case has no comparison named `shown` (or none named
    // "effects" for withEffects), or the frames do not match its result (size, compared
    // channels).
    void addCase(const compare::SuiteCase& suiteCase, const image::Frame& reference, const image::Frame& test,
                 std::string_view shown = "model", const image::Frame* withEffects = nullptr);
    // A case without frames: its statistics and gates only.
    void addCase(const compare::SuiteCase& suiteCase);

    // The page's memory per frame pixel, for a caller's budget: what it keeps of each case
    // with frames (both frames' shown channels, at most 12, and the error as halves, the
    // class byte, the heat map's RGB; base64 of data zlib cannot make larger than 0.1%),
    // and what one addCase allocates while it encodes (one frame's halves, packed,
    // compressed and in base64, the errors as double, float and half).
    static constexpr std::size_t keptBytesPerCasePixel = (2 * 12 * 2 + 2 + 1 + 3) * 4 / 3 + 1;
    static constexpr std::size_t encodingBytesPerPixel = 12 * 2 * 3 + 12 * 2 * 4 / 3 + sizeof(double) + sizeof(float) + 2;

    // An SVG document (svgPlot's text, svg_plot.h) shown with a suite's cases, under a
    // title. Throws std::invalid_argument unless svg starts with "<svg".
    void addFigure(const std::string& suite, std::string title, std::string svg);

    // An animation shown with a suite's cases: one picture per track for each frame,
    // the tracks side by side (two to a row from four tracks on), stepped together by
    // play/pause and a frame slider, zoomed together by clicking. Returns its index for
    // addAnimationFrame. Throws std::invalid_argument for no tracks.
    std::size_t addAnimation(const std::string& suite, std::string title, std::string caption,
                             std::vector<AnimationTrack> tracks);
    // Appends a frame: pictures[t] is track t's picture, its track's layer drawn as
    // 8-bit levels as image::writePng draws R, G, B; caption is a line shown under it.
    // Throws std::invalid_argument for a bad index, a picture count unlike the track
    // count, a picture without its track's channels or of another size than the
    // animation's first.
    void addAnimationFrame(std::size_t animation, std::span<const image::Frame* const> pictures,
                           std::string caption);

    // Replaces the animation's caption (one computed from its frames, once they are in).
    // Throws std::invalid_argument for a bad index.
    void setAnimationCaption(std::size_t animation, std::string caption);

    // The part of every picture the animation keeps (x0, y0, x1, y1, inclusive, in
    // picture pixels): where what matters is, stored at its own resolution and shown
    // whole. Must come before the first frame. Throws std::invalid_argument for a bad
    // index, an empty box or frames already added; addAnimationFrame throws when the
    // box reaches outside the pictures.
    void setAnimationCrop(std::size_t animation, int x0, int y0, int x1, int y1);

    std::size_t caseCount() const { return cases.size(); }

    // The run's provenance record (README, "Provenance"): the page's Provenance section
    // shows it, then each case's own record (SuiteCase::provenance) as it was added.
    void setProvenance(image::Provenance record) { runRecord = std::move(record); }

    // Lines about the run as a whole (compare::SuiteReport::notes: the shader check's
    // diagnosis over every scene), shown at the top of the page.
    void setRunNotes(std::vector<std::string> notes) { runNotes = std::move(notes); }

    // The page.
    std::string html() const;
    // html() written atomically; throws image::ImageError naming the path.
    void write(const std::filesystem::path& path) const;

private:
    struct Blob {
        std::string description;  // JSON text: how to decode it
        std::string base64;
    };
    struct Animation {
        std::string title;
        std::string caption;
        std::vector<AnimationTrack> tracks;
        int width = 0;  // of every stored (cropped) picture; 0 before the first frame
        int height = 0;
        int frameWidth = 0;  // of the pictures given
        int frameHeight = 0;
        std::optional<std::array<int, 4>> crop;  // the whole picture unless set
        std::vector<std::vector<std::size_t>> frames;  // blob per track, per frame
        std::vector<std::string> captions;
    };
    struct Suite {
        std::string name;
        std::vector<std::size_t> cases;
        std::vector<std::pair<std::string, std::string>> figures;  // title, SVG
        std::vector<Animation> animations;
    };

    Suite& suiteNamed(const std::string& name);
    // The animation addAnimation numbered so; throws std::invalid_argument for a bad index.
    Animation& animationAt(std::size_t animation);
    // Stores a blob once: an identical one added before is reused. Returns its index.
    std::size_t addBlob(std::string description, std::string base64);
    // The frame's channels as half planes; with a base frame (stored as blob baseBlob),
    // each plane cheaper as its difference from the base's is stored so.
    std::size_t addPlanesBlob(const image::Frame& frame, const std::vector<std::string>& channels,
                              const image::Frame* base = nullptr, std::size_t baseBlob = 0);

    std::string title;
    // How instructive a case is, to pick the one the page opens on: (rank of the most
    // telling region's kind, minus the number of kinds of region, its energy lost),
    // compared lexicographically; all 0 for none.
    struct Lesson {
        // A case whose gates failed (2) or warned (1) comes before any lesson: in a run
        // that fails (a student's shader, a CI gate), the failure is what to see first.
        int breached = 0;
        int rank = 0;
        int fewerKinds = 0;
        double energyLost = 0.0;
        auto operator<=>(const Lesson&) const = default;
    };
    static Lesson lessonOf(const compare::Result& result);

    std::vector<std::string> cases;  // each case's JSON text
    std::vector<Lesson> lessons;     // per case
    std::vector<compare::Verdict> verdicts;
    image::Provenance runRecord;
    std::vector<std::string> runNotes;
    std::vector<std::pair<std::string, image::Provenance>> caseRecords;  // "suite [name]", its record
    std::vector<Suite> suites;
    std::vector<Blob> blobs;
    std::map<std::string, std::size_t> blobIndex;  // description + payload -> index
    std::vector<std::pair<std::size_t, std::size_t>> animationIndex;  // (suite, animation)
};

// The encodings the page decodes, exposed for tests.
namespace html_detail {

// IEEE 754 binary16 bits of v, rounded to nearest, ties to even; beyond the largest
// half (65504) +-infinity; NaN stays NaN (quiet); below the smallest subnormal, +-0.
std::uint16_t halfBits(float v);
// The value those bits stand for (exact: every half is a float).
float halfValue(std::uint16_t bits);

// Planes of width x height halves, row-major, each transformed for compression: along
// each row d[x] = h[x] - h[x - 1] (mod 2^16, h[-1] = 0), then all the low bytes of the
// plane, then all its high bytes. Returned concatenated in the given order.
std::vector<std::uint8_t> packHalfPlanes(int width, int height, std::span<const std::vector<std::uint16_t>> planes);

// RFC 4648 base64 with padding, no line breaks.
std::string base64(std::span<const std::uint8_t> bytes);

// A zlib (RFC 1950) stream of bytes at the given level (1 fastest .. 9 smallest): what
// DecompressionStream("deflate") reads. Throws std::runtime_error if zlib fails.
std::vector<std::uint8_t> zlibCompress(std::span<const std::uint8_t> bytes, int level = 6);

}  // namespace html_detail

}  // namespace shadecheck::report
