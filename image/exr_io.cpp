// Reading and writing Frames as OpenEXR files.
#include "image/exr_io.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStdIO.h>
#include <ImfStringAttribute.h>

#include "image/file_access.h"
#include "image/image_error.h"

namespace shadecheck::image {

namespace {

constexpr std::array<unsigned char, 4> exrMagic{0x76, 0x2f, 0x31, 0x01};

Imf::Compression toImf(ExrCompression compression) {
    switch (compression) {
        case ExrCompression::none: return Imf::NO_COMPRESSION;
        case ExrCompression::zip: return Imf::ZIP_COMPRESSION;
    }
    throw std::invalid_argument("unknown ExrCompression value");
}

Imf::Header headerFor(const Frame& frame, ExrCompression compression) {
    // Header(width, height) sets display window = data window = (0,0)-(w-1,h-1).
    Imf::Header header(frame.width(), frame.height());
    header.compression() = toImf(compression);
    for (const std::string& name : frame.channelNames()) {
        header.channels().insert(name, Imf::Channel(Imf::FLOAT));
    }
    // Throws (and we report) if a key clashes with a standard attribute of another
    // type, such as "compression".
    for (const auto& [key, value] : frame.metadata()) {
        header.insert(key, Imf::StringAttribute(value));
    }
    return header;
}

// The frame's size for a data window, or ImageError if it cannot be a Frame.
Frame frameFor(const Imath::Box2i& window, const std::filesystem::path& path) {
    // 64-bit so a hostile window such as (-2^31, 2^31-1) cannot overflow.
    std::int64_t width = std::int64_t{window.max.x} - window.min.x + 1;
    std::int64_t height = std::int64_t{window.max.y} - window.min.y + 1;
    if (width <= 0 || height <= 0 || width > Frame::maxSide || height > Frame::maxSide) {
        throw ImageError(path, "unsupported data window size " + std::to_string(width) + "x" +
                                   std::to_string(height));
    }
    try {
        return Frame(static_cast<int>(width), static_cast<int>(height));
    } catch (const std::invalid_argument& tooLarge) {
        throw ImageError(path, tooLarge.what());
    }
}

Frame readOpenExr(const std::filesystem::path& path) {
    Imf::InputFile file(path.c_str());
    const Imf::Header& header = file.header();
    const Imath::Box2i& window = header.dataWindow();
    Frame frame = frameFor(window, path);

    Imf::FrameBuffer buffer;
    for (auto it = header.channels().begin(); it != header.channels().end(); ++it) {
        if (it.channel().xSampling != 1 || it.channel().ySampling != 1) {
            throw ImageError(path, std::string("channel ") + it.name() +
                                       " is subsampled, which is not supported");
        }
        std::span<float> pixels = frame.addChannel(it.name());
        // Slice::Make offsets the base pointer by the window's origin, so that
        // OpenEXR's absolute pixel (min.x, min.y) lands on our pixels[0]. Asking
        // for FLOAT makes OpenEXR convert HALF and UINT channels as it reads.
        buffer.insert(it.name(), Imf::Slice::Make(Imf::FLOAT, pixels.data(), window));
    }
    for (auto it = header.begin(); it != header.end(); ++it) {
        // "type" says what kind of part this is (scanline, tiled, deep) in multi-part
        // files; it describes the file, not the image, and would mislead writeExr.
        if (std::string_view(it.name()) == "type") continue;
        if (const auto* text = dynamic_cast<const Imf::StringAttribute*>(&it.attribute())) {
            frame.metadata()[it.name()] = text->value();
        }
    }
    if (!file.isComplete()) throw ImageError(path, "truncated file (pixel data is missing)");
    file.setFrameBuffer(buffer);
    file.readPixels(window.min.y, window.max.y);
    return frame;
}

}  // namespace

bool hasExrMagic(std::span<const unsigned char> bytes) {
    return bytes.size() >= exrMagic.size() &&
           std::equal(exrMagic.begin(), exrMagic.end(), bytes.begin());
}

void writeExr(const Frame& frame, const std::filesystem::path& path, ExrCompression compression) {
    // OpenEXR refuses an empty channel list too, but with the temporary's name in its message.
    if (frame.channelNames().empty()) {
        throw ImageError(path, "cannot write OpenEXR file: frame has no channels");
    }
    detail::writeAtomically(path, [&](std::ofstream& out, const std::filesystem::path& temp) {
        Imf::Header header = headerFor(frame, compression);
        Imf::FrameBuffer buffer;
        const std::size_t rowBytes = sizeof(float) * static_cast<std::size_t>(frame.width());
        for (const std::string& name : frame.channelNames()) {
            // OpenEXR only reads through the pointer when writing; the cast is its API.
            char* base = reinterpret_cast<char*>(const_cast<float*>(frame.channel(name).data()));
            buffer.insert(name, Imf::Slice(Imf::FLOAT, base, sizeof(float), rowBytes));
        }
        Imf::StdOFStream stream(out, temp.c_str());
        {
            Imf::OutputFile file(stream, header);
            file.setFrameBuffer(buffer);
            file.writePixels(frame.height());
        }
        // OutputFile's destructor writes the line offset table and swallows errors;
        // they stay visible in out's state, which writeAtomically checks after close.
    });
}

Frame readExr(const std::filesystem::path& path) {
    std::vector<unsigned char> head = detail::readFileBytes(path, exrMagic.size());
    if (!hasExrMagic(head)) throw ImageError(path, "not an OpenEXR file (bad magic number)");
    try {
        return readOpenExr(path);
    } catch (const ImageError&) {
        throw;
    } catch (const std::exception& failure) {
        throw ImageError(path, std::string("cannot read OpenEXR file: ") + failure.what());
    }
}

}  // namespace shadecheck::image
