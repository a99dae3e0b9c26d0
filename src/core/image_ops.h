// CPU image helpers for the CLI and the debug views: text labels (stb_easy_font) and the
// labelled side-by-side sheet of techniques.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "unilight/image.h"

namespace unilight::core {

// Draws text with its top-left corner at (x, y); each font pixel becomes scale x scale pixels.
// Returns the text's width in pixels.
int drawText(Image& image, int x, int y, const std::string& text, int scale, glm::u8vec3 color);
int textWidth(const std::string& text, int scale);

// Fills a rectangle (clipped to the image).
void fillRect(Image& image, int x, int y, int w, int h, glm::u8vec3 color);

// Images side by side (all the same size), each with its label in a strip above it.
Image composeSheet(const std::vector<Image>& images, const std::vector<std::string>& labels);

}  // namespace unilight::core
