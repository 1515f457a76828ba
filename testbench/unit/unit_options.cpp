#include "testbench/unit/unit_options.h"

#include "testbench/unit/csv_reader.h"
#include "model/errors.h"

#include <tuple>

namespace bumpsim {

namespace {

constexpr int min_index_bits = 4, max_index_bits = 16;

// "float", or the index width as a plain integer; nullopt otherwise.
std::optional<int> parse_tables(const std::string& t) {
    if (t == "float") return 0;
    if (t.empty() || t.size() > 2 || t.find_first_not_of("0123456789") != std::string::npos)
        return std::nullopt;
    const int bits = std::stoi(t);
    if (bits < min_index_bits || bits > max_index_bits) return std::nullopt;
    return bits;
}

}  // namespace

numeric_config numeric_options::config() const {
    const auto bits = parse_tables(tables);
    if (!bits) throw user_error("--tables: '" + tables + "' is neither 'float' nor an index width 4..16");
    numeric_config c;
    c.float_mode = *bits == 0;
    if (!c.float_mode) c.index_bits = *bits;
    c.entry_bits = entry_bits;
    c.datapath_bits = datapath_bits;
    c.light_index_bits = light_index_bits;
    c.validate();  // the options were range-checked already; this only guards the model's rules
    return c;
}

CLI::Validator finite_in(double lo, double hi) {
    const std::string range =
        "[" + CLI::detail::to_string(lo) + ", " + CLI::detail::to_string(hi) + "]";
    return CLI::Validator(
        [lo, hi, range](std::string& s) -> std::string {
            const auto v = parse_finite_number(s);
            if (!v) return "'" + s + "' is not a finite number";
            if (*v < lo || *v > hi) return "'" + s + "' is out of range " + range;
            return {};
        },
        "in " + range);
}

void add_algorithm_option(CLI::App* cmd, std::string& algorithm,
                          const std::vector<std::string>& names) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    cmd->add_option("--algorithm", algorithm, "one of: " + list)
        ->required()
        ->check(CLI::IsMember(names));
}

void add_numeric_options(CLI::App* cmd, numeric_options& o, bool with_light_tables) {
    cmd->add_option("--tables", o.tables,
                    "'float' (exact functions, unquantised arithmetic) or the ROM index width "
                    "in bits, 4..16 (bit-accurate mode)")
        ->required()
        ->check(CLI::Validator(
            [](std::string& s) -> std::string {
                return parse_tables(s) ? std::string()
                                       : "'" + s + "' is neither 'float' nor an index width 4..16";
            },
            "float|4..16"));
    cmd->add_option("--entry-bits", o.entry_bits, "ROM entry width in bits, 8..32")
        ->check(CLI::Range(8, 32))
        ->capture_default_str();
    cmd->add_option("--datapath-bits", o.datapath_bits,
                    "adder and multiplier width in bits, 16..32 (the paper's: 32)")
        ->check(CLI::Range(16, 32))
        ->capture_default_str();
    if (with_light_tables)
        cmd->add_option("--light-index-bits", o.light_index_bits,
                        "index width of the diffuse and specular light tables, 4..16 "
                        "(default: the --tables width)")
            ->check(CLI::Range(min_index_bits, max_index_bits));
}

void add_phong_options(CLI::App* cmd, phong_params& p) {
    // Upper bounds far above any sensible value keep every product finite.
    constexpr double max_coefficient = 1e3, max_intensity = 1e6;
    for (auto [name, value, what] : {std::tuple{"--ka", &p.ka, "ambient coefficient"},
                                     std::tuple{"--kd", &p.kd, "diffuse coefficient"},
                                     std::tuple{"--ks", &p.ks, "specular coefficient"}})
        cmd->add_option(name, *value, std::string(what) + ", 0..1000")
            ->check(finite_in(0, max_coefficient))
            ->capture_default_str();
    cmd->add_option("--shininess", p.shininess, "Phong exponent n, 1..1024")
        ->check(finite_in(1, 1024))
        ->capture_default_str();
    cmd->add_option("--ambient-intensity", p.ambient_intensity, "Ia, 0..1e6")
        ->check(finite_in(0, max_intensity))
        ->capture_default_str();
    cmd->add_option("--light-intensity", p.light_intensity, "Ii, 0..1e6")
        ->check(finite_in(0, max_intensity))
        ->capture_default_str();
}

}  // namespace bumpsim
