// PNG through libpng. Its errors come back as a longjmp to the setjmp in each function below,
// which is why nothing with a destructor is created between a setjmp and the end of its
// function: what a reader or writer holds lives in the caller's frame (PngRead, PngWrite).
#include <png.h>

#include <csetjmp>
#include <cstring>

#include "codecs.hpp"

namespace cganrrt::core::codecs {

namespace {

// libpng's messages go into the image's error rather than to stderr.
void on_error(png_structp png, png_const_charp message) {
  auto* error = static_cast<std::string*>(png_get_error_ptr(png));
  if (error != nullptr && error->empty()) *error = message;
  png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}

struct Source {
  std::string_view bytes;
  std::size_t at = 0;
};
void read_bytes(png_structp png, png_bytep out, png_size_t n) {
  auto* source = static_cast<Source*>(png_get_io_ptr(png));
  if (source->bytes.size() - source->at < n) png_error(png, "the file ends inside the image");
  std::memcpy(out, source->bytes.data() + source->at, n);
  source->at += n;
}

struct PngRead {
  png_structp png = nullptr;
  png_infop info = nullptr;
  Source source;
  std::vector<png_bytep> rows;
  ~PngRead() { png_destroy_read_struct(&png, &info, nullptr); }
};

// Sets up the transforms for `layout` after the header is read; false when kStored needs no
// pixels (a colour or 16-bit image, which the caller refuses).
bool choose_layout(PngRead& r, Layout layout, Decoded& out) {
  const int type = png_get_color_type(r.png, r.info);
  out.width = static_cast<int>(png_get_image_width(r.png, r.info));
  out.height = static_cast<int>(png_get_image_height(r.png, r.info));
  out.bit_depth = png_get_bit_depth(r.png, r.info);
  if (layout == Layout::kStored) {
    out.channels = png_get_channels(r.png, r.info);
    if (type == PNG_COLOR_TYPE_PALETTE) out.channels = 3;
    if (out.channels != 1 || out.bit_depth > 8) return false;
    if (out.bit_depth < 8) png_set_expand_gray_1_2_4_to_8(r.png);
    out.bit_depth = 8;
  } else {
    png_set_expand(r.png);
    png_set_strip_16(r.png);
    png_set_strip_alpha(r.png);
    if ((type & PNG_COLOR_MASK_COLOR) == 0) png_set_gray_to_rgb(r.png);
    out.channels = 3;
  }
  png_set_interlace_handling(r.png);
  png_read_update_info(r.png, r.info);
  return true;
}

void read_png(PngRead& r, Layout layout, Decoded& out) {
  if (setjmp(png_jmpbuf(r.png))) return;
  png_set_read_fn(r.png, &r.source, read_bytes);
  // The caller has checked the header's size against the pixel limit.
  png_set_user_limits(r.png, 0x7fffffff, 0x7fffffff);
  png_read_info(r.png, r.info);
  if (!choose_layout(r, layout, out)) return;
  const std::size_t stride = static_cast<std::size_t>(out.width) * out.channels;
  if (png_get_rowbytes(r.png, r.info) != stride) png_error(r.png, "unexpected row layout");
  out.pixels.resize(stride * static_cast<std::size_t>(out.height));
  r.rows.resize(static_cast<std::size_t>(out.height));
  for (int y = 0; y < out.height; ++y) r.rows[y] = out.pixels.data() + stride * y;
  png_read_image(r.png, r.rows.data());
  png_read_end(r.png, nullptr);
}

struct PngWrite {
  png_structp png = nullptr;
  png_infop info = nullptr;
  std::vector<std::uint8_t> bytes;
  std::vector<png_bytep> rows;
  ~PngWrite() { png_destroy_write_struct(&png, &info); }
};
void write_bytes(png_structp png, png_bytep data, png_size_t n) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + n);
}
void flush_bytes(png_structp) {}

void write_png(PngWrite& w, const std::uint8_t* pixels, int width, int height, int channels,
               int compression) {
  if (setjmp(png_jmpbuf(w.png))) return;
  png_set_write_fn(w.png, &w.bytes, write_bytes, flush_bytes);
  png_set_IHDR(w.png, w.info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               channels == 1 ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(w.png, compression);
  png_write_info(w.png, w.info);
  const std::size_t stride = static_cast<std::size_t>(width) * channels;
  w.rows.resize(static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) w.rows[y] = const_cast<std::uint8_t*>(pixels) + stride * y;
  png_write_image(w.png, w.rows.data());
  png_write_end(w.png, nullptr);
}

}  // namespace

Decoded decode_png(std::string_view bytes, Layout layout) {
  Decoded out;
  PngRead r;
  r.source.bytes = bytes;
  r.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &out.error, on_error, on_warning);
  if (r.png != nullptr) r.info = png_create_info_struct(r.png);
  if (r.info == nullptr) {
    out.error = "out of memory";
    return out;
  }
  read_png(r, layout, out);
  if (!out.error.empty()) out.pixels.clear();
  return out;
}

std::vector<std::uint8_t> encode_png(const std::uint8_t* pixels, int width, int height,
                                     int channels, int compression) {
  std::string error;
  PngWrite w;
  w.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, on_error, on_warning);
  if (w.png != nullptr) w.info = png_create_info_struct(w.png);
  if (w.info == nullptr) return {};
  write_png(w, pixels, width, height, channels, compression);
  if (!error.empty()) return {};
  return std::move(w.bytes);
}

}  // namespace cganrrt::core::codecs
