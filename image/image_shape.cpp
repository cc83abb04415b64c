#include "image/image_shape.h"

#include <cstdio>
#include <exception>
#include <memory>

#include <ImfChannelList.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <stb_image.h>

#include "image/exr_io.h"
#include "image/file_access.h"

namespace shadecheck::image {

std::optional<ImageShape> readImageShape(const std::filesystem::path& path) {
    try {
        const std::vector<unsigned char> head = detail::readFileBytes(path, 4);
        if (hasExrMagic(head)) {
            // InputFile reads the header only; the pixels are read on request.
            const Imf::InputFile file(path.c_str());
            const Imath::Box2i& window = file.header().dataWindow();
            ImageShape shape{window.max.x - window.min.x + 1, window.max.y - window.min.y + 1, 0};
            for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it) {
                ++shape.channels;
            }
            return shape;
        }
        std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
        int width = 0, height = 0, components = 0;
        if (!file || !stbi_info_from_file(file.get(), &width, &height, &components)) return std::nullopt;
        // readImage gives grey and grey-alpha files R, G, B (and A) as well.
        const std::size_t size = static_cast<std::size_t>(components);
        return ImageShape{width, height, components == 2 || components == 4 ? 4u : 3u, 4 * size};
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

}  // namespace shadecheck::image
