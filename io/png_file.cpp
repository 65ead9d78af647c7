#include "io/png_file.h"

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>

#include "core/error.h"
#include "io/atomic_file.h"

namespace gs {

namespace {

constexpr std::size_t kMaxImageBytes = std::size_t{1} << 30;  // [B] a damaged header is not an OOM

// libpng reports errors through a callback that must not return; it longjmps back into the
// setjmp-protected functions below, which therefore hold only trivially destructible locals.
struct PngError {
  char message[256] = "";
};

[[noreturn]] void on_png_error(png_structp png, png_const_charp message) {
  auto* error = static_cast<PngError*>(png_get_error_ptr(png));
  std::snprintf(error->message, sizeof(error->message), "%s", message);
  png_longjmp(png, 1);
}

// Warnings (an unusual ancillary chunk, an sRGB profile quirk) do not affect the pixels read.
void on_png_warning(png_structp, png_const_charp) {}

class PngWriteHandle {
 public:
  explicit PngWriteHandle(PngError* error)
      : png_(png_create_write_struct(PNG_LIBPNG_VER_STRING, error, on_png_error, on_png_warning)),
        info_(png_ ? png_create_info_struct(png_) : nullptr) {}
  ~PngWriteHandle() { png_destroy_write_struct(&png_, &info_); }
  PngWriteHandle(const PngWriteHandle&) = delete;
  PngWriteHandle& operator=(const PngWriteHandle&) = delete;
  png_structp png() const { return png_; }
  png_infop info() const { return info_; }

 private:
  png_structp png_;
  png_infop info_;
};

class PngReadHandle {
 public:
  explicit PngReadHandle(PngError* error)
      : png_(png_create_read_struct(PNG_LIBPNG_VER_STRING, error, on_png_error, on_png_warning)),
        info_(png_ ? png_create_info_struct(png_) : nullptr) {}
  ~PngReadHandle() { png_destroy_read_struct(&png_, &info_, nullptr); }
  PngReadHandle(const PngReadHandle&) = delete;
  PngReadHandle& operator=(const PngReadHandle&) = delete;
  png_structp png() const { return png_; }
  png_infop info() const { return info_; }

 private:
  png_structp png_;
  png_infop info_;
};

bool encode_rgba(png_structp png, png_infop info, std::FILE* stream, int width, int height,
                 const std::uint8_t* rgba) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, stream);
  // zlib level 1: half the encoding time of the default 6 for ~20 % larger files (measured on the
  // golden frames); a run writing a frame every step is otherwise bound by its PNG encoders.
  png_set_compression_level(png, 1);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  const std::size_t stride = static_cast<std::size_t>(width) * 4;
  for (int y = 0; y < height; ++y) png_write_row(png, rgba + static_cast<std::size_t>(y) * stride);
  png_write_end(png, nullptr);
  return true;
}

// Reads the header and sets the transforms that turn every colour type and depth into 8-bit RGBA.
bool decode_header(png_structp png, png_infop info, std::FILE* stream, png_uint_32* width,
                   png_uint_32* height, std::size_t* row_bytes) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, stream);
  png_read_info(png, info);
  const int color_type = png_get_color_type(png, info);
  png_set_expand(png);  // palette -> RGB, gray below 8 bits -> 8, tRNS -> alpha
  png_set_scale_16(png);
  if (color_type == PNG_COLOR_TYPE_GRAY || color_type == PNG_COLOR_TYPE_GRAY_ALPHA)
    png_set_gray_to_rgb(png);
  if (!(color_type & PNG_COLOR_MASK_ALPHA) && !png_get_valid(png, info, PNG_INFO_tRNS))
    png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  *width = png_get_image_width(png, info);
  *height = png_get_image_height(png, info);
  *row_bytes = png_get_rowbytes(png, info);
  return true;
}

bool decode_rows(png_structp png, png_infop info, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  png_read_end(png, info);
  return true;
}

class InputStream {
 public:
  explicit InputStream(const std::string& path) : stream_(std::fopen(path.c_str(), "rb")) {}
  ~InputStream() {
    if (stream_) std::fclose(stream_);
  }
  InputStream(const InputStream&) = delete;
  InputStream& operator=(const InputStream&) = delete;
  std::FILE* get() const { return stream_; }

 private:
  std::FILE* stream_;
};

}  // namespace

void write_png(const std::string& path, int width, int height, const std::uint8_t* rgba) {
  if (width <= 0 || height <= 0 || !rgba)
    throw RunError("cannot write PNG '" + path + "': image is " + std::to_string(width) + "x" +
                   std::to_string(height) + (rgba ? "" : " without pixels") +
                   "; width and height must be positive");
  AtomicFile file(path);
  PngError error;
  PngWriteHandle handle(&error);
  if (!handle.info()) throw RunError("cannot write PNG '" + path + "': libpng out of memory");
  if (!encode_rgba(handle.png(), handle.info(), file.stream(), width, height, rgba))
    throw RunError("cannot write PNG '" + path + "': " + error.message);
  file.commit();
}

PngImage read_png(const std::string& path) {
  InputStream stream(path);
  if (!stream.get()) throw InputError("cannot read PNG '" + path + "': " + std::strerror(errno));
  png_byte signature[8] = {};
  if (std::fread(signature, 1, sizeof(signature), stream.get()) != sizeof(signature) ||
      png_sig_cmp(signature, 0, sizeof(signature)) != 0)
    throw InputError("cannot read PNG '" + path + "': not a PNG file (bad signature)");
  PngError error;
  PngReadHandle handle(&error);
  if (!handle.info()) throw InputError("cannot read PNG '" + path + "': libpng out of memory");
  png_set_sig_bytes(handle.png(), sizeof(signature));
  png_uint_32 width = 0, height = 0;
  std::size_t row_bytes = 0;
  if (!decode_header(handle.png(), handle.info(), stream.get(), &width, &height, &row_bytes))
    throw InputError("cannot read PNG '" + path + "': " + error.message);
  if (row_bytes != static_cast<std::size_t>(width) * 4)
    throw InputError("cannot read PNG '" + path + "': unsupported pixel layout");
  if (row_bytes * height > kMaxImageBytes)
    throw InputError("cannot read PNG '" + path + "': image of " + std::to_string(width) + "x" +
                     std::to_string(height) + " px is larger than the 1 GiB this reader allows");
  PngImage image;
  image.width = static_cast<int>(width);
  image.height = static_cast<int>(height);
  image.rgba.resize(row_bytes * height);
  std::vector<png_bytep> rows(height);
  for (png_uint_32 y = 0; y < height; ++y) rows[y] = image.rgba.data() + y * row_bytes;
  if (!decode_rows(handle.png(), handle.info(), rows.data()))
    throw InputError("cannot read PNG '" + path + "': " + error.message);
  return image;
}

std::string frame_filename(long long frame_number) {
  if (frame_number < 0)
    throw RunError("frame number " + std::to_string(frame_number) + " is negative");
  char name[32];
  std::snprintf(name, sizeof(name), "frame_%06lld.png", frame_number);
  return name;
}

}  // namespace gs
