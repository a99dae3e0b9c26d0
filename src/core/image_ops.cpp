#include "core/image_ops.h"

#include <algorithm>
#include <cstring>

#include <stb_easy_font.h>

#include "unilight/error.h"

namespace unilight::core {

void fillRect(Image& img, int x, int y, int w, int h, glm::u8vec3 c) {
  int x0 = std::max(0, x), y0 = std::max(0, y);
  int x1 = std::min(int(img.width), x + w), y1 = std::min(int(img.height), y + h);
  for (int yy = y0; yy < y1; ++yy)
    for (int xx = x0; xx < x1; ++xx) {
      uint8_t* p = &img.rgba[(size_t(yy) * img.width + size_t(xx)) * 4];
      p[0] = c.r; p[1] = c.g; p[2] = c.b; p[3] = 255;
    }
}

int textWidth(const std::string& text, int scale) {
  return stb_easy_font_width(const_cast<char*>(text.c_str())) * scale;
}

int drawText(Image& img, int x, int y, const std::string& text, int scale, glm::u8vec3 color) {
  // stb_easy_font emits axis-aligned quads: 4 vertices of (x, y, z, rgba) each.
  struct FontVertex { float x, y, z; unsigned char rgba[4]; };
  std::vector<FontVertex> quads(text.size() * 70 * 4 + 4);
  int n = stb_easy_font_print(0, 0, const_cast<char*>(text.c_str()), nullptr, quads.data(),
                              int(quads.size() * sizeof(FontVertex)));
  for (int q = 0; q < n; ++q) {
    const FontVertex* v = &quads[size_t(q) * 4];
    int qx0 = int(v[0].x), qy0 = int(v[0].y), qx1 = int(v[2].x), qy1 = int(v[2].y);
    fillRect(img, x + qx0 * scale, y + qy0 * scale, (qx1 - qx0) * scale, (qy1 - qy0) * scale, color);
  }
  return textWidth(text, scale);
}

Image composeSheet(const std::vector<Image>& images, const std::vector<std::string>& labels) {
  if (images.empty()) throw Error(ErrorKind::InvalidArgument, "no images for the sheet");
  const uint32_t w = images[0].width, h = images[0].height;
  const int scale = std::max(1, int(h) / 160);
  const int strip = 14 * scale, gap = 4;
  Image sheet;
  sheet.width = uint32_t(images.size()) * w + uint32_t(images.size() - 1) * gap;
  sheet.height = h + uint32_t(strip);
  sheet.rgba.assign(size_t(sheet.width) * sheet.height * 4, 0);
  fillRect(sheet, 0, 0, int(sheet.width), int(sheet.height), {24, 24, 24});
  for (size_t i = 0; i < images.size(); ++i) {
    const Image& img = images[i];
    if (img.width != w || img.height != h)
      throw Error(ErrorKind::InvalidArgument, "sheet images differ in size");
    const uint32_t x0 = uint32_t(i) * (w + gap);
    for (uint32_t y = 0; y < h; ++y)
      std::memcpy(&sheet.rgba[((size_t(y) + strip) * sheet.width + x0) * 4], &img.rgba[size_t(y) * w * 4],
                  size_t(w) * 4);
    const std::string& label = i < labels.size() ? labels[i] : std::string();
    drawText(sheet, int(x0) + 3 * scale, 3 * scale, label, scale, {235, 235, 235});
  }
  return sheet;
}

}  // namespace unilight::core
