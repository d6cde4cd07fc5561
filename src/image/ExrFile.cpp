#include "image/ExrFile.h"

#include <exception>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>

#include "core/Error.h"

namespace ptvr::exr {

void writeRgbaFloat(const std::string& file, int width, int height, const std::vector<float>& rgba,
                    const std::string& path) {
  try {
    Imf::Header header(width, height);
    header.compression() = Imf::ZIP_COMPRESSION;
    Imf::FrameBuffer fb;
    const std::size_t px = 4 * sizeof(float), row = px * std::size_t(width);
    const char* names[4] = {"R", "G", "B", "A"};
    for (int c = 0; c < 4; ++c) {
      header.channels().insert(names[c], Imf::Channel(Imf::FLOAT));
      fb.insert(names[c], Imf::Slice(Imf::FLOAT, const_cast<char*>(reinterpret_cast<const char*>(rgba.data() + c)),
                                     px, row));
    }
    Imf::OutputFile out(file.c_str(), header);
    out.setFrameBuffer(fb);
    out.writePixels(height);
  } catch (const std::exception& e) {
    throw Error("writeImage: " + path + ": " + e.what());
  }
}

Pixels read(const std::string& path) {
  try {
    Imf::InputFile in(path.c_str());
    const Imath::Box2i dw = in.header().dataWindow();
    Pixels p;
    p.width = dw.max.x - dw.min.x + 1;
    p.height = dw.max.y - dw.min.y + 1;
    if (p.width < 1 || p.height < 1) throw Error("readImage: " + path + ": no pixels");
    p.rgba.assign(std::size_t(p.width) * std::size_t(p.height) * 4, 0.f);
    const Imf::ChannelList& channels = in.header().channels();
    const bool grey = !channels.findChannel("R") && channels.findChannel("Y");
    const std::size_t px = 4 * sizeof(float), row = px * std::size_t(p.width);
    // The slice's base is offset so that the data window's corner lands on element 0.
    char* base = reinterpret_cast<char*>(p.rgba.data()) - std::ptrdiff_t(dw.min.x) * std::ptrdiff_t(px) -
                 std::ptrdiff_t(dw.min.y) * std::ptrdiff_t(row);
    Imf::FrameBuffer fb;
    // A channel the file lacks is filled: 0 for colour, 1 for alpha. A grey file's Y goes
    // to R and is copied to G and B below.
    const char* names[4] = {grey ? "Y" : "R", "G", "B", "A"};
    for (int c = 0; c < 4; ++c) {
      if (grey && (c == 1 || c == 2)) continue;
      fb.insert(names[c], Imf::Slice(Imf::FLOAT, base + std::size_t(c) * sizeof(float), px, row, 1, 1,
                                     c == 3 ? 1.0 : 0.0));
    }
    in.setFrameBuffer(fb);
    in.readPixels(dw.min.y, dw.max.y);
    if (grey)
      for (std::size_t i = 0; i < p.rgba.size(); i += 4) p.rgba[i + 1] = p.rgba[i + 2] = p.rgba[i];
    return p;
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error("readImage: " + path + ": " + e.what());
  }
}

}  // namespace ptvr::exr
