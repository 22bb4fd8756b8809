#pragma once
// The case's [[walls]] as solids (docs/guide.md, "Obstacles, slopes and plates"): where a point lies
// inside one, and how deep. The scene lays its wall and dummy particles on the lattice points
// inside them (src/particles/scene_setup.cpp); the health check and the probes ask them where
// fluid cannot be.
//  - a polygon (closed): its inside (even-odd rule);
//  - a polyline (open): a plate laid on its right, walking from the first vertex to the last,
//    2 T thick: the strips 2 T wide on the right of its segments, joined at each vertex by
//    the wedge they leave open there. T = (layers + 1) dr0, so that each face carries a wall
//    line and the dummies that fill 2h behind it.
#include <string>
#include <vector>

#include "settings.hpp"

namespace wisp {

class SolidWalls {
public:
    SolidWalls() = default;
    SolidWalls(const std::vector<WallShape>& shapes, double layer_depth);

    bool empty() const { return shapes_.empty(); }
    std::size_t size() const { return shapes_.size(); }
    // The first shape whose solid holds (x, z), or -1.
    int shape_at(double x, double z) const;
    bool contains(double x, double z) const { return shape_at(x, z) >= 0; }
    bool in_shape(std::size_t k, double x, double z) const { return inside(shapes_[k], x, z); }
    // For a point inside a solid: its distance to that solid's nearest face (m); 0 outside.
    double depth(double x, double z) const;
    // T: the depth of a face's wall line and dummies.
    double layer_depth() const { return layer_depth_; }
    // Shape k moved by (dx, dz) from where the case file puts it (a moving wall).
    void place(std::size_t k, double dx, double dz) { shapes_[k].dx = dx, shapes_[k].dz = dz; }

private:
    struct Shape {
        std::vector<double> x, z;
        bool closed = true;
        double xmin = 0, xmax = 0, zmin = 0, zmax = 0;   // the solid's bounding box, where the case file puts it
        double dx = 0, dz = 0;                           // how far it has moved from there
    };
    bool inside(const Shape& s, double x, double z) const;
    double depth_in(const Shape& s, double x, double z) const;

    std::vector<Shape> shapes_;
    double layer_depth_ = 0.0;
};

// The case's [[walls]], each face T = (boundary layers + 1) dr0 deep.
inline SolidWalls solid_walls(const Settings& s) { return SolidWalls(s.walls, (s.dummy_layers + 1) * s.domain.dr0); }

// Whether (px, pz) lies inside the polygon of vertices (x, z) (even-odd rule).
bool inside_polygon(const std::vector<double>& x, const std::vector<double>& z, double px, double pz);

// The area of the polygon of vertices (x, z) (the shoelace formula; 0 for no area).
double polygon_area(const std::vector<double>& x, const std::vector<double>& z);

// The length of a shape's outline: all its edges for a polygon, its segments for a polyline.
double outline_length(const WallShape& w);

// The highest z of the polygon's outline above x (its edges that span x), or -infinity.
double polygon_top(const std::vector<double>& x, const std::vector<double>& z, double px);

// The shortest distance from (x, z) to the segment (ax, az)-(bx, bz).
double distance_to_segment(double x, double z, double ax, double az, double bx, double bz);

// The first problem of a [[walls]] shape's vertices ("" if none): too few, a zero-length
// edge, edges that cross (a polygon must be simple), a polygon of no area.
std::string shape_problem(const WallShape& w);

}  // namespace wisp
