#include "traces/fragment_csv.h"

#include "model/errors.h"
#include "traces/trace_writers.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace bumpsim {

namespace {

constexpr int default_rect_edge = 16;  // pixels

shading_options reference_shading(const shading_options& configured) {
    shading_options s;
    s.rotation = "reference";
    s.illumination = "reference";
    s.numeric = configured.numeric;
    return s;
}

// The map's own texels (not the encoded bytes) at the pipeline's taps and weights, filtered like
// filter_normal (unit vectors summed, renormalised): N' without the texel quantisation.
polar unquantised_sample(const normal_map& m, const fragment& f, const texture_options& t) {
    const sample_taps taps = taps_for(m.width, m.height, f.u, f.v, t.sampling);
    polar texel = m.texels[static_cast<size_t>(taps.y[0]) * m.width + taps.x[0]];
    if (taps.count > 1) {
        glm::dvec3 sum{0.0};
        for (int i = 0; i < taps.count; ++i)
            sum += (taps.weight[i] / 65536.0) *
                   to_cartesian(m.texels[static_cast<size_t>(taps.y[i]) * m.width + taps.x[i]]);
        texel = to_polar(sum);
    }
    return bump_vector_in_reference_frame(texel, f, t.twist_correction);
}

void put_polar(std::vector<double>& row, const polar& p) {
    row.push_back(degrees(p.phi));
    row.push_back(degrees(p.theta));
}

void put_pixel(std::vector<double>& row, const rgba8& p) {
    for (int c = 0; c < 3; ++c) row.push_back(p[c]);
}

}  // namespace

pixel_rect parse_pixel_rect(const std::string& text, const std::string& option, int width, int height) {
    const std::string where = option + " " + text + ": ";
    pixel_rect r;
    char extra = 0;
    if (std::sscanf(text.c_str(), "%d,%d,%d,%d%c", &r.x0, &r.y0, &r.x1, &r.y1, &extra) != 4)
        throw user_error(where + "expected X0,Y0,X1,Y1 (four integers: inclusive pixel corners)");
    if (r.x0 < 0 || r.y0 < 0 || r.x0 > r.x1 || r.y0 > r.y1 || r.x1 >= width || r.y1 >= height)
        throw user_error(where + "must satisfy 0 <= X0 <= X1 < " + std::to_string(width) + " and 0 <= Y0 <= Y1 < " +
                         std::to_string(height) + " (the frame)");
    return r;
}

pixel_rect central_rect(int width, int height) {
    const int w = std::min(width, default_rect_edge), h = std::min(height, default_rect_edge);
    const int x0 = (width - w) / 2, y0 = (height - h) / 2;
    return {x0, y0, x0 + w - 1, y0 + h - 1};
}

std::vector<std::string> fragment_csv_columns(int light_count) {
    std::vector<std::string> c{"x", "y", "object", "specular", "u", "v", "n_phi_deg", "n_theta_deg", "twist_deg"};
    auto lights = [&](const std::string& prefix, const std::string& suffix, bool dots) {
        for (int k = 0; k < light_count; ++k) {
            const std::string l = prefix + "l" + std::to_string(k) + suffix, h = prefix + "h" + std::to_string(k) + suffix;
            for (const std::string& v : {l, h}) {
                c.push_back(v + "_phi_deg");
                c.push_back(v + "_theta_deg");
            }
            if (dots) {
                c.push_back(prefix + "n_dot_l" + std::to_string(k));
                c.push_back(prefix + "n_dot_h" + std::to_string(k));
            }
        }
    };
    lights("", "", false);  // interpolated
    for (const std::string prefix : {"", "ref_"}) {
        c.push_back(prefix + "n_perturbed_phi_deg");
        c.push_back(prefix + "n_perturbed_theta_deg");
        lights(prefix, "_rot", true);
        for (const char* v : {"intensity", "pixel_r", "pixel_g", "pixel_b"}) c.push_back(prefix + v);
    }
    c.push_back("err_n_perturbed_deg");
    for (int k = 0; k < light_count; ++k) {
        c.push_back("err_l" + std::to_string(k) + "_rot_deg");
        c.push_back("err_h" + std::to_string(k) + "_rot_deg");
    }
    c.push_back("err_intensity");
    c.push_back("err_pixel");
    return c;
}

std::vector<double> fragment_row(const fragment& f, const fragment_row_inputs& in) {
    const int lights = in.light_count;
    std::vector<double> row{static_cast<double>(f.x), static_cast<double>(f.y), static_cast<double>(f.object),
                            f.specular ? 1.0 : 0.0, f.u, f.v, degrees(f.n.phi), degrees(f.n.theta),
                            degrees(f.twist)};
    for (int k = 0; k < lights; ++k) {
        put_polar(row, f.l[k]);
        put_polar(row, f.h[k]);
    }

    // The pipeline's values, the dot products recomputed by the same algorithm. An unrotated
    // fragment (no bump map) was shaded from the interpolated N, L, H: those are its values.
    put_polar(row, f.n_perturbed);
    for (int k = 0; k < lights; ++k) {
        put_polar(row, shading_light(f, k));
        put_polar(row, shading_half(f, k));
        const shade_result r =
            in.illumination->shade(shading_light(f, k), f.specular ? &shading_half(f, k) : nullptr, shading_normal(f));
        row.push_back(r.n_dot_l);
        row.push_back(r.n_dot_h);
    }
    row.push_back(f.intensity);
    put_pixel(row, f.pixel);

    // The reference pipeline on the same interpolated inputs.
    const polar n_ref = in.bump_map ? unquantised_sample(*in.bump_map, f, *in.texture) : polar{};
    std::array<polar, max_lights> l_ref{}, h_ref{};
    double intensity = 0.0;
    put_polar(row, n_ref);
    for (int k = 0; k < lights; ++k) {
        l_ref[k] = in.reference_rotation->rotate(f.l[k], f.n);
        if (f.specular) h_ref[k] = in.reference_rotation->rotate(f.h[k], f.n);
        put_polar(row, l_ref[k]);
        put_polar(row, h_ref[k]);
        const shade_result r = in.reference_illumination->shade(l_ref[k], f.specular ? &h_ref[k] : nullptr, n_ref);
        row.push_back(r.n_dot_l);
        row.push_back(r.n_dot_h);
        intensity = k == 0 ? r.intensity : in.reference_illumination->accumulate_light(intensity, r.intensity);
    }
    const rgba8 pixel = modulate(f.base_color, intensity);
    row.push_back(intensity);
    put_pixel(row, pixel);

    row.push_back(degrees(angle_between(f.n_perturbed, n_ref)));
    for (int k = 0; k < lights; ++k) {
        // nothing rotated, no rotation error
        row.push_back(f.unrotated ? 0.0 : degrees(angle_between(f.l_ref[k], l_ref[k])));
        row.push_back(f.specular && !f.unrotated ? degrees(angle_between(f.h_ref[k], h_ref[k])) : 0.0);
    }
    row.push_back(f.intensity - intensity);
    int pixel_error = 0;
    for (int c = 0; c < 3; ++c) pixel_error = std::max(pixel_error, std::abs(f.pixel[c] - pixel[c]));
    row.push_back(pixel_error);
    return row;
}

fragment_csv::fragment_csv(const std::string& path, const pixel_rect& rect, const scene_data& scene,
                           const pipeline_config& config, const std::vector<std::string>& comment)
    : path_(path),
      comment_(comment),
      rect_(rect),
      scene_(scene),
      texture_(config.frame.texture),
      illumination_(scene, config.frame.shading),
      reference_illumination_(scene, reference_shading(config.frame.shading)),
      reference_rotation_(make_rotation("reference", config.frame.shading.numeric)),
      file_(path) {}

void fragment_csv::shaded(const fragment_batch& batch) {
    const raster_block& b = batch.region;  // a block wholly outside the rectangle costs one test
    if (b.x0 > rect_.x1 || b.x0 + b.width <= rect_.x0 || b.y0 > rect_.y1 || b.y0 + b.height <= rect_.y0) return;
    for (const fragment& f : batch.fragments) {
        if (!rect_.contains(f.x, f.y)) continue;
        const scene_object& o = scene_.objects[f.object];
        fragment_row_inputs in;
        in.illumination = &illumination_.for_object(f.object);
        in.reference_rotation = reference_rotation_.get();
        in.reference_illumination = &reference_illumination_.for_object(f.object);
        in.bump_map = o.bump_map >= 0 ? &scene_.bump_maps[o.bump_map] : nullptr;
        in.texture = &texture_;
        in.light_count = scene_.light_count;
        rows_.emplace_back(static_cast<uint32_t>(f.y) << 16 | f.x, fragment_row(f, in));
    }
}

void fragment_csv::commit() {
    std::sort(rows_.begin(), rows_.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::ostream& out = file_.stream();
    for (const std::string& line : comment_) out << "# " << header_text(line) << "\n";
    const std::vector<std::string> columns = fragment_csv_columns(scene_.light_count);
    for (size_t i = 0; i < columns.size(); ++i) out << (i ? "," : "") << columns[i];
    out << "\n";
    char buf[32];
    for (const auto& [key, values] : rows_) {
        for (size_t i = 0; i < values.size(); ++i) {
            std::snprintf(buf, sizeof buf, "%.17g", values[i]);  // reads back exactly
            out << (i ? "," : "") << buf;
        }
        out << "\n";
    }
    file_.commit();
}

}  // namespace bumpsim
