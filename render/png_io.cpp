#include "png_io.hpp"

#include <png.h>

#include <csetjmp>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "offscreen_context.hpp"

namespace granudamp {

namespace {

// libpng reports errors by longjmp; exceptions must not cross its C frames. The message is
// kept here and thrown once control is back in C++.
struct ErrorSink {
  char message[256] = "libpng error";
};

void pngError(png_structp png, png_const_charp message) {
  auto* sink = static_cast<ErrorSink*>(png_get_error_ptr(png));
  std::snprintf(sink->message, sizeof sink->message, "%s", message);
  std::longjmp(png_jmpbuf(png), 1);
}
void pngWarning(png_structp, png_const_charp) {}

struct File {
  std::FILE* f;
  ~File() {
    if (f) std::fclose(f);
  }
};

// Writes `image` into `file`; messages name `path`, the file it will become.
void writePngFile(const std::string& file, const std::string& path, const Image& image) {
  File out{std::fopen(file.c_str(), "wb")};
  if (!out.f) throw RenderError(path + ": cannot open for writing: " + std::strerror(errno));
  ErrorSink sink;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, pngError, pngWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw RenderError(path + ": libpng could not start");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw RenderError(path + ": " + sink.message);
  }
  png_init_io(png, out.f);
  png_set_compression_level(png, 1);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) {
    png_write_row(png, const_cast<png_bytep>(image.pixel(0, y)));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fflush(out.f) != 0) throw RenderError(path + ": write failed: " + std::strerror(errno));
}

}  // namespace

void writePng(const std::string& path, const Image& image) {
  // Under a .part name until whole: a full disk leaves no PNG a reader would take for whole.
  const std::string part = path + ".part";
  try {
    writePngFile(part, path, image);
  } catch (const RenderError&) {
    std::remove(part.c_str());
    throw;
  }
  if (std::rename(part.c_str(), path.c_str()) != 0) {
    std::remove(part.c_str());
    throw RenderError(path + ": cannot move the finished file into place");
  }
}

Image readPng(const std::string& path) {
  File file{std::fopen(path.c_str(), "rb")};
  if (!file.f) throw RenderError(path + ": cannot open for reading");
  ErrorSink sink;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &sink, pngError, pngWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    throw RenderError(path + ": libpng could not start");
  }
  Image image;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw RenderError(path + ": " + sink.message);
  }
  png_init_io(png, file.f);
  png_read_info(png, info);
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_gray_to_rgb(png);
  png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
  png_read_update_info(png, info);
  image.width = static_cast<int>(png_get_image_width(png, info));
  image.height = static_cast<int>(png_get_image_height(png, info));
  image.rgba.resize(4 * static_cast<std::size_t>(image.width) * image.height);
  if (setjmp(png_jmpbuf(png))) {  // again: the image changed since the first setjmp
    png_destroy_read_struct(&png, &info, nullptr);
    throw RenderError(path + ": " + sink.message);
  }
  for (int y = 0; y < image.height; ++y) png_read_row(png, image.pixel(0, y), nullptr);
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return image;
}

}  // namespace granudamp
