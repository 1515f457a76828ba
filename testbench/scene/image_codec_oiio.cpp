// The OpenImageIO implementation of image_codec (testbench/scene/image_codec.h), built as the shared
// module libbumpsim_oiio.so: the only code that includes OpenImageIO.
#include "testbench/scene/image_codec.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <memory>

namespace bumpsim {
namespace {

std::string from_buffer(OIIO::ImageBuf& buf, float_image& out) {
    if (!buf.read(0, 0, /*force=*/true, OIIO::TypeDesc::FLOAT)) {
        std::string why = buf.geterror();
        if (why.empty()) why = "unreadable or unsupported image";
        return "cannot read image: " + why;
    }
    const OIIO::ImageSpec& spec = buf.spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) return "image has zero size";
    out.width = spec.width;
    out.height = spec.height;
    out.channels = spec.nchannels;
    out.values.assign(size_t(spec.width) * spec.height * spec.nchannels, 0.0f);
    OIIO::ROI roi = buf.roi();
    roi.zend = roi.zbegin + 1;  // a volume image: its first slice
    if (!buf.get_pixels(roi, OIIO::TypeDesc::FLOAT, out.values.data()))
        return "cannot read pixels: " + buf.geterror();
    return "";
}

// An ImageBuf wrapping the image's bytes (no copy; the image must outlive it).
OIIO::ImageBuf wrap(const image8& i) {
    OIIO::ImageSpec spec(i.width, i.height, i.channels, OIIO::TypeDesc::UINT8);
    return OIIO::ImageBuf(spec, const_cast<uint8_t*>(i.values.data()));
}

class oiio_codec final : public image_codec {
public:
    std::string read(const std::string& path, const void* bytes, std::size_t size,
                     float_image& out) const override {
        // Alpha as the file stores it (unassociated in PNG, TIFF): OIIO would premultiply by default.
        OIIO::ImageSpec config;
        config.attribute("oiio:UnassociatedAlpha", 1);
        if (bytes) {
            OIIO::Filesystem::IOMemReader reader(const_cast<void*>(bytes), size);
            OIIO::ImageBuf buf(path, 0, 0, nullptr, &config, &reader);
            return from_buffer(buf, out);
        }
        OIIO::ImageBuf buf(path, 0, 0, nullptr, &config);
        return from_buffer(buf, out);
    }

    std::string write(const std::string& path, const image8& image) const override {
        OIIO::ImageSpec spec(image.width, image.height, image.channels, OIIO::TypeDesc::UINT8);
        if (image.channels == 4) spec.alpha_channel = 3;
        spec.attribute("oiio:UnassociatedAlpha", 1);  // the bytes as given, not divided by alpha
        OIIO::ImageBuf buf(spec, const_cast<uint8_t*>(image.values.data()));
        if (!buf.write(path, OIIO::TypeDesc::UINT8)) {
            std::string why = buf.geterror();
            return why.empty() ? "write failed" : why;
        }
        return "";
    }

    std::string compare_rgb(const image8& a, const image8& b, float fail_threshold, float warn_threshold,
                            codec_comparison& out) const override {
        const OIIO::ImageBuf ba = wrap(a), bb = wrap(b);
        OIIO::ROI rgb = ba.roi();
        rgb.chbegin = 0;
        rgb.chend = 3;
        const auto r = OIIO::ImageBufAlgo::compare(ba, bb, fail_threshold, warn_threshold, rgb, /*nthreads=*/1);
        if (r.error) {
            std::string why = OIIO::geterror();
            return why.empty() ? "comparison failed" : why;
        }
        out.rms_error = r.rms_error;
        out.mean_error = r.meanerror;
        out.max_error = r.maxerror;
        out.max_x = r.maxx;
        out.max_y = r.maxy;
        out.max_channel = r.maxc;
        out.warnings = r.nwarn;
        return "";
    }

    std::string resize_box(const float_image& in, float_image& out) const override {
        OIIO::ImageSpec spec(in.width, in.height, in.channels, OIIO::TypeDesc::FLOAT);
        const OIIO::ImageBuf src(spec, const_cast<float*>(in.values.data()));
        OIIO::ImageSpec out_spec(out.width, out.height, out.channels, OIIO::TypeDesc::FLOAT);
        OIIO::ImageBuf dst(out_spec, out.values.data());
        if (!OIIO::ImageBufAlgo::resize(dst, src, "box", 0.0f, OIIO::ROI::All(), /*nthreads=*/1))
            return dst.geterror();
        return "";
    }
};

}  // namespace
}  // namespace bumpsim

extern "C" __attribute__((visibility("default"))) const bumpsim::image_codec* bumpsim_image_codec_v1() {
    static const bumpsim::oiio_codec codec;
    return &codec;
}
