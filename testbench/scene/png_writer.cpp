#include "testbench/scene/png_writer.h"

#include <png.h>
#include <zlib.h>

#include <csetjmp>
#include <cstdlib>
#include <cstdio>
#include <memory>
#include <vector>

namespace bumpsim {

namespace {

struct png_failure {
    std::string why;
};

void on_error(png_structp png, png_const_charp message) {
    static_cast<png_failure*>(png_get_error_ptr(png))->why = message;
    png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}

int color_type_of(int channels) {
    switch (channels) {
        case 1: return PNG_COLOR_TYPE_GRAY;
        case 2: return PNG_COLOR_TYPE_GRAY_ALPHA;
        case 3: return PNG_COLOR_TYPE_RGB;
        default: return PNG_COLOR_TYPE_RGB_ALPHA;
    }
}

// A filtered byte's cost in libpng's choice of filter: the byte taken as signed, |b| for
// b < 128 and 256 - b otherwise.
inline uint8_t cost(uint8_t b) {
    const uint8_t negated = uint8_t(-b);
    return b < negated ? b : negated;
}

// The PNG specification's Paeth predictor of a byte from the one to its left (a), above (b)
// and above left (c), in 16-bit steps without branches so that its loop vectorises.
inline uint8_t paeth_predictor(uint8_t a, uint8_t b, uint8_t c) {
    const int16_t p = int16_t(b - c), q = int16_t(a - c), s = int16_t(p + q);
    const int16_t pa = std::abs(p), pb = std::abs(q), pc = std::abs(s);
    const uint8_t b_or_c = pb <= pc ? b : c;
    return (pa <= pb) & (pa <= pc) ? a : b_or_c;
}

// The sum of cost(filtered(i)) over [begin, end), in blocks of 256 bytes summed in 16 bits
// (256 x 128 fits), which the compiler vectorises.
template <typename Filtered>
uint32_t cost_sum(size_t begin, size_t end, Filtered filtered) {
    uint32_t sum = 0;
    for (size_t block = begin; block < end; block += 256) {
        const size_t stop = end - block < 256 ? end : block + 256;
        uint16_t block_sum = 0;
        for (size_t i = block; i < stop; ++i) block_sum = uint16_t(block_sum + cost(filtered(i)));
        sum += block_sum;
    }
    return sum;
}

// The filter libpng 1.6 gives a row when every filter is allowed (its default for 8-bit
// images; png_write_find_filter): the least sum of the filtered bytes' costs among None, Sub,
// Up, Average and Paeth, the first of them on a tie. `bpp` bytes per pixel, `prev` the row
// above. Handing the choice to libpng (png_set_filter) lets it filter the row once instead of
// trying all five in scalar code, which was a fifth of a 10 %-coverage frame's instructions.
// Same bytes: tests/scene/test_image_files.cpp writes images of every kind both ways.
int libpng_filter_choice(const uint8_t* row, const uint8_t* prev, size_t n, size_t bpp) {
    uint32_t sums[5] = {0, 0, 0, 0, 0};
    for (size_t i = 0; i < bpp; ++i) {  // no pixel to the left: Sub is None, Paeth is Up
        sums[1] += cost(row[i]);
        sums[2] += cost(uint8_t(row[i] - prev[i]));
        sums[3] += cost(uint8_t(row[i] - prev[i] / 2));
        sums[4] += cost(uint8_t(row[i] - prev[i]));
    }
    sums[0] += cost_sum(0, n, [&](size_t i) { return row[i]; });
    sums[1] += cost_sum(bpp, n, [&](size_t i) { return uint8_t(row[i] - row[i - bpp]); });
    sums[2] += cost_sum(bpp, n, [&](size_t i) { return uint8_t(row[i] - prev[i]); });
    sums[3] += cost_sum(bpp, n, [&](size_t i) { return uint8_t(row[i] - ((row[i - bpp] + prev[i]) >> 1)); });
    sums[4] += cost_sum(bpp, n, [&](size_t i) {
        return uint8_t(row[i] - paeth_predictor(row[i - bpp], prev[i], prev[i - bpp]));
    });
    static const int masks[5] = {PNG_FILTER_NONE, PNG_FILTER_SUB, PNG_FILTER_UP, PNG_FILTER_AVG, PNG_FILTER_PAETH};
    int best = 0;
    for (int f = 1; f < 5; ++f)
        if (sums[f] < sums[best]) best = f;
    return masks[best];
}

// The first C bytes of each of `n` pixels of `pixel_bytes` bytes, packed.
template <int C>
void copy_channels(const uint8_t* from, int pixel_bytes, int n, uint8_t* to) {
    for (int x = 0; x < n; ++x)
        for (int c = 0; c < C; ++c) to[x * C + c] = from[x * pixel_bytes + c];
}

}  // namespace

void image8_view::pack_row(int y, uint8_t* out) const {
    const uint8_t* source = data + static_cast<size_t>(y) * width * pixel_bytes;
    switch (channels) {  // the channel count a constant of the loop
        case 1: copy_channels<1>(source, pixel_bytes, width, out); break;
        case 2: copy_channels<2>(source, pixel_bytes, width, out); break;
        case 3: copy_channels<3>(source, pixel_bytes, width, out); break;
        default: copy_channels<4>(source, pixel_bytes, width, out); break;
    }
}

image8 packed(const image8_view& view) {
    image8 out(view.width, view.height, view.channels);
    const size_t row_bytes = static_cast<size_t>(view.width) * view.channels;
    for (int y = 0; y < view.height; ++y) view.pack_row(y, out.values.data() + y * row_bytes);
    return out;
}

std::string write_png(const std::string& path, const image8_view& image) {
    if (image.channels < 1 || image.channels > 4) return "a PNG has 1 to 4 channels";
    // The rows as PNG pixels (the view's first `channels` bytes of each pixel), two of them: a
    // row and the one above. Sums of a row's costs fit in 32 bits below 2^24 bytes a row.
    const size_t row_bytes = static_cast<size_t>(image.width) * image.channels;
    const size_t source_row_bytes = static_cast<size_t>(image.width) * image.pixel_bytes;
    const bool already_packed = image.pixel_bytes == image.channels;
    const bool choose_here = image.width > 1 && row_bytes < (size_t(1) << 24);
    std::vector<uint8_t> rows(already_packed ? 0 : 2 * row_bytes);
    std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "wb"), &std::fclose);
    if (!file) return "cannot open for writing";
    png_failure failure;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &failure, on_error, on_warning);
    if (!png) return "libpng: out of memory";
    png_infop info = png_create_info_struct(png);
    if (!info) {
        png_destroy_write_struct(&png, nullptr);
        return "libpng: out of memory";
    }
    // libpng reports errors by longjmp: nothing with a destructor may live between here and
    // the calls below.
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return "libpng: " + failure.why;
    }
    png_init_io(png, file.get());
    png_set_compression_level(png, 6);
    png_set_compression_strategy(png, Z_DEFAULT_STRATEGY);  // libpng's own choice for filtered rows is Z_FILTERED
    png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
                 color_type_of(image.channels), PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_set_oFFs(png, info, 0, 0, PNG_OFFSET_PIXEL);
    png_write_info(png, info);
    // libpng's own choice of filter for the first row (its filter buffers are made then) and
    // on images one pixel wide (fewer filters), the same choice made here for the others
    // (libpng_filter_choice).
    const uint8_t* above = nullptr;
    for (int y = 0; y < image.height; ++y) {
        const uint8_t* source = image.data + y * source_row_bytes;
        const uint8_t* row = source;
        if (!already_packed) {
            uint8_t* out = rows.data() + (y % 2) * row_bytes;
            image.pack_row(y, out);
            row = out;
        }
        if (y > 0 && choose_here)
            png_set_filter(png, PNG_FILTER_TYPE_BASE,
                           libpng_filter_choice(row, above, row_bytes, static_cast<size_t>(image.channels)));
        png_write_row(png, const_cast<png_bytep>(row));
        above = row;
    }
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    if (std::fflush(file.get()) != 0 || std::ferror(file.get())) return "write failed";
    return "";
}

}  // namespace bumpsim
