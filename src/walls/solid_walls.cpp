#include "solid_walls.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace wisp {

namespace {
// > 0 where (x, z) lies left of the line a -> b (times the segment's length).
double cross(double ax, double az, double bx, double bz, double x, double z) {
    return (bx - ax) * (z - az) - (bz - az) * (x - ax);
}

std::size_t edge_count(const WallShape& w) { return w.closed ? w.x.size() : w.x.size() - 1; }

bool segments_cross(double ax, double az, double bx, double bz, double cx, double cz, double dx, double dz) {
    const double d1 = cross(ax, az, bx, bz, cx, cz), d2 = cross(ax, az, bx, bz, dx, dz);
    const double d3 = cross(cx, cz, dx, dz, ax, az), d4 = cross(cx, cz, dx, dz, bx, bz);
    return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0;
}
}  // namespace

bool inside_polygon(const std::vector<double>& x, const std::vector<double>& z, double px, double pz) {
    bool in = false;   // count the edges a ray to +x crosses
    const std::size_t n = x.size();
    for (std::size_t a = 0, b = n - 1; a < n; b = a++)
        if ((z[a] > pz) != (z[b] > pz) && px < x[b] + (x[a] - x[b]) * (pz - z[b]) / (z[a] - z[b])) in = !in;
    return in;
}

double polygon_area(const std::vector<double>& x, const std::vector<double>& z) {
    const std::size_t n = x.size();
    double area2 = 0;
    for (std::size_t a = 0; a < n; ++a) area2 += x[a] * z[(a + 1) % n] - x[(a + 1) % n] * z[a];
    return 0.5 * std::fabs(area2);
}

double outline_length(const WallShape& w) {
    double length = 0;
    for (std::size_t a = 0; a < edge_count(w); ++a) {
        const std::size_t b = (a + 1) % w.x.size();
        length += std::hypot(w.x[b] - w.x[a], w.z[b] - w.z[a]);
    }
    return length;
}

double polygon_top(const std::vector<double>& x, const std::vector<double>& z, double px) {
    double top = -std::numeric_limits<double>::infinity();
    const std::size_t n = x.size();
    for (std::size_t a = 0, b = n - 1; a < n; b = a++) {
        if (std::min(x[a], x[b]) > px || std::max(x[a], x[b]) < px) continue;
        top = std::max(top, x[a] == x[b] ? std::max(z[a], z[b]) : z[b] + (z[a] - z[b]) * (px - x[b]) / (x[a] - x[b]));
    }
    return top;
}

double distance_to_segment(double x, double z, double ax, double az, double bx, double bz) {
    const double ex = bx - ax, ez = bz - az, len2 = ex * ex + ez * ez;
    const double t = len2 > 0 ? std::clamp(((x - ax) * ex + (z - az) * ez) / len2, 0.0, 1.0) : 0.0;
    return std::hypot(x - ax - t * ex, z - az - t * ez);
}

std::string shape_problem(const WallShape& w) {
    const std::size_t n = w.x.size(), least = w.closed ? 3 : 2;
    if (n < least) return "expected at least " + std::to_string(least) + " vertices [[x, z], ...] in m";
    const std::size_t edges = edge_count(w);
    for (std::size_t e = 0; e < edges; ++e) {
        const std::size_t a = e, b = (e + 1) % n;
        if (w.x[a] == w.x[b] && w.z[a] == w.z[b]) return "vertices " + std::to_string(a) + " and " + std::to_string(b) + " coincide";
    }
    for (std::size_t e = 0; e < edges; ++e)
        for (std::size_t f = e + 2; f < edges; ++f) {
            if (w.closed && e == 0 && f == edges - 1) continue;   // they share vertex 0
            const std::size_t a = e, b = (e + 1) % n, c = f, d = (f + 1) % n;
            if (segments_cross(w.x[a], w.z[a], w.x[b], w.z[b], w.x[c], w.z[c], w.x[d], w.z[d]))
                return "edges " + std::to_string(e) + " and " + std::to_string(f) + " cross (the outline must not cross itself)";
        }
    if (w.closed && polygon_area(w.x, w.z) == 0) return "the polygon has no area";
    return "";
}

SolidWalls::SolidWalls(const std::vector<WallShape>& shapes, double layer_depth) : layer_depth_(layer_depth) {
    for (const WallShape& w : shapes) {
        Shape s;
        s.x = w.x, s.z = w.z, s.closed = w.closed;
        const double margin = w.closed ? 0.0 : 2.0 * layer_depth;   // a plate reaches 2 T beyond its line
        s.xmin = *std::min_element(s.x.begin(), s.x.end()) - margin, s.xmax = *std::max_element(s.x.begin(), s.x.end()) + margin;
        s.zmin = *std::min_element(s.z.begin(), s.z.end()) - margin, s.zmax = *std::max_element(s.z.begin(), s.z.end()) + margin;
        shapes_.push_back(std::move(s));
    }
}

bool SolidWalls::inside(const Shape& s, double x, double z) const {
    x -= s.dx, z -= s.dz;
    if (x < s.xmin || x > s.xmax || z < s.zmin || z > s.zmax) return false;
    const std::size_t n = s.x.size();
    if (s.closed) return inside_polygon(s.x, s.z, x, z);
    const double width = 2.0 * layer_depth_;
    for (std::size_t a = 0; a + 1 < n; ++a) {   // the strip right of segment a
        const double ex = s.x[a + 1] - s.x[a], ez = s.z[a + 1] - s.z[a], len = std::hypot(ex, ez);
        const double along = ((x - s.x[a]) * ex + (z - s.z[a]) * ez) / len;
        const double left = cross(s.x[a], s.z[a], s.x[a + 1], s.z[a + 1], x, z) / len;
        if (along >= 0 && along <= len && left < 0 && left > -width) return true;
    }
    for (std::size_t v = 1; v + 1 < n; ++v)   // the wedge at vertex v: right of both its segments' lines
        if (std::hypot(x - s.x[v], z - s.z[v]) < width && cross(s.x[v - 1], s.z[v - 1], s.x[v], s.z[v], x, z) < 0 &&
            cross(s.x[v], s.z[v], s.x[v + 1], s.z[v + 1], x, z) < 0)
            return true;
    return false;
}

int SolidWalls::shape_at(double x, double z) const {
    for (std::size_t k = 0; k < shapes_.size(); ++k)
        if (inside(shapes_[k], x, z)) return static_cast<int>(k);
    return -1;
}

double SolidWalls::depth_in(const Shape& s, double x, double z) const {
    x -= s.dx, z -= s.dz;
    const std::size_t n = s.x.size();
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t a = 0; a + (s.closed ? 0 : 1) < n; ++a) {
        const std::size_t b = (a + 1) % n;
        d = std::min(d, distance_to_segment(x, z, s.x[a], s.z[a], s.x[b], s.z[b]));
    }
    return s.closed ? d : std::max(0.0, std::min(d, 2.0 * layer_depth_ - d));   // a plate: the nearer of its two faces
}

double SolidWalls::depth(double x, double z) const {
    const int k = shape_at(x, z);
    return k < 0 ? 0.0 : depth_in(shapes_[k], x, z);
}

}  // namespace wisp
