#pragma once
// The figures docs/tests.md quotes from the tests, read from its one table ("What the tests
// guarantee"), so that the documents and the tests cannot drift apart: a test reports each
// figure it measures by the row's id, and fails if the value is not the one docs/tests.md gives
// (to the rounding of its last digit, a stated "± tol", or within a range "a to b") or if
// it breaks the row's bound ("< x", "<= x", "> x", ">= x"). A change of a default that
// moves a figure therefore fails its test until docs/tests.md follows.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace wisp::test {

struct DocumentedFigure {
    double lo = 0, hi = 0;            // the figure's value, as an interval
    std::string bound_op;             // "<", "<=", ">", ">="
    double bound = 0;
    std::string text, bound_text;     // as written
};

namespace detail {
inline std::string trim(const std::string& s) {
    const auto a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
    return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

// Half a unit of the last digit written: "1.64" -> 0.005, "640" -> 0.5, "2e-4" -> 0.5e-4.
inline double rounding_of(const std::string& number) {
    const std::size_t e = number.find_first_of("eE");
    const std::string mantissa = number.substr(0, e);
    const int exponent = e == std::string::npos ? 0 : std::stoi(number.substr(e + 1));
    const std::size_t dot = mantissa.find('.');
    const int decimals = dot == std::string::npos ? 0 : static_cast<int>(mantissa.size() - dot - 1);
    return 0.5 * std::pow(10.0, exponent - decimals);
}

inline DocumentedFigure parse_row(const std::string& figure, const std::string& bound, const std::string& where) {
    DocumentedFigure f;
    f.text = figure, f.bound_text = bound;
    const std::size_t to = figure.find(" to "), pm = figure.find("±");
    if (to != std::string::npos) {
        f.lo = std::stod(figure.substr(0, to)), f.hi = std::stod(figure.substr(to + 4));
    } else if (pm != std::string::npos) {
        const double v = std::stod(figure.substr(0, pm)), tol = std::stod(figure.substr(pm + 2));
        f.lo = v - tol, f.hi = v + tol;
    } else {
        const double v = std::stod(figure), r = rounding_of(trim(figure));
        f.lo = v - r * (1 + 1e-9), f.hi = v + r * (1 + 1e-9);
    }
    std::istringstream b(bound);
    b >> f.bound_op >> f.bound;
    if (!b || (f.bound_op != "<" && f.bound_op != "<=" && f.bound_op != ">" && f.bound_op != ">="))
        throw std::runtime_error(where + ": the bound '" + bound + "' is not '< x', '<= x', '> x' or '>= x'");
    return f;
}

// Rows of docs/tests.md's table: | `id` guarantee | figure | bound | settings | test |
inline std::map<std::string, DocumentedFigure> read_table() {
    const std::string path = std::string(WISP_SOURCE_DIR) + "/docs/tests.md";
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": cannot be read");
    std::map<std::string, DocumentedFigure> rows;
    std::string line;
    bool inside = false;
    while (std::getline(in, line)) {
        if (line.rfind("## ", 0) == 0) inside = line == "## What the tests guarantee";
        if (!inside || line.rfind("| `", 0) != 0) continue;
        std::vector<std::string> cells;
        std::stringstream row(line.substr(1));
        for (std::string cell; std::getline(row, cell, '|');) cells.push_back(trim(cell));
        const std::size_t close = cells.at(0).find('`', 1);
        const std::string id = cells[0].substr(1, close - 1);
        if (cells.size() < 5) throw std::runtime_error(path + ": row '" + id + "' has fewer than 5 cells");
        if (!rows.emplace(id, parse_row(cells[1], cells[2], path + ", row '" + id + "'")).second)
            throw std::runtime_error(path + ": two rows '" + id + "'");
    }
    return rows;
}
}  // namespace detail

// docs/tests.md's table, read once, by id.
inline const std::map<std::string, DocumentedFigure>& documented_figures() {
    static const std::map<std::string, DocumentedFigure> table = detail::read_table();
    return table;
}

inline const DocumentedFigure& documented_figure(const std::string& id) {
    const auto& table = documented_figures();
    const auto it = table.find(id);
    if (it == table.end()) throw std::runtime_error("docs/tests.md, \"What the tests guarantee\": no row '" + id + "'");
    return it->second;
}

// Reports `value` as the figure of row `id` and checks it against docs/tests.md: the figure as
// written, and the bound.
inline void figure(const std::string& id, double value) {
    const DocumentedFigure& f = documented_figure(id);
    std::printf("figure %s = %.6g (docs/tests.md: %s, bound %s)\n", id.c_str(), value, f.text.c_str(), f.bound_text.c_str());
    std::fflush(stdout);
    INFO("figure '" << id << "' = " << value << "; docs/tests.md gives " << f.text << ", bound " << f.bound_text);
    CHECK(value >= f.lo);
    CHECK(value <= f.hi);
    if (f.bound_op == "<") CHECK(value < f.bound);
    if (f.bound_op == "<=") CHECK(value <= f.bound);
    if (f.bound_op == ">") CHECK(value > f.bound);
    if (f.bound_op == ">=") CHECK(value >= f.bound);
}

}  // namespace wisp::test
