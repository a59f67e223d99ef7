// The quadrilateral mesher on gmsh's API (cs/fem/quad_mesher.hpp).
//
// gmsh keeps one global model, so the remesh calls it from one thread; it is
// initialised and finalised around each mesh, with one thread of its own,
// so that a mesh depends on its input alone (the same bits for any OpenMP
// thread count of the solver).
#include "cs/fem/quad_mesher.hpp"

#include "cs/fem/rezone.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

namespace cs::fem {

namespace {

/// The worst shape quality (cs/fem/rezone.hpp) a recombined mesh may have.
constexpr double kMinQuality = 0.05;

/// gmsh::initialize() … gmsh::finalize() for one mesh.
struct GmshScope {
  GmshScope() {
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::option::setNumber("General.NumThreads", 1);
    gmsh::option::setNumber("Mesh.MaxNumThreads2D", 1);
    // An error inside the meshing is logged, not thrown: thrown there it can
    // reach a frame that does not pass it on and abort the process. What a
    // failed mesh leaves (a triangle, a folded element) is checked after.
    gmsh::option::setNumber("General.AbortOnError", 0);
  }
  ~GmshScope() { gmsh::finalize(); }
  GmshScope(const GmshScope&) = delete;
  GmshScope& operator=(const GmshScope&) = delete;
};

std::string last_error() {
  std::string e;
  try {
    gmsh::logger::getLastError(e);
  } catch (...) {
  }
  return e.empty() ? "no message" : e;
}

/// One try at the size field × `scale`. Without `subdivide`: the blossom
/// recombination; false when it leaves a triangle, or pairs two triangles
/// into a quadrilateral with a straight angle (two boundary edges in line;
/// shape quality below kMinQuality). With `subdivide`: the same at twice the
/// size, then every element split (Mesh.SubdivisionAlgorithm 1: a
/// quadrilateral into four, a triangle left over into three), which always
/// leaves quadrilaterals only; each boundary edge is then split at its middle.
bool try_mesh(const QuadMesherInput& in, double scale, bool subdivide, QuadMesh& out) {
  GmshScope gmsh_scope;
  const std::size_t n = in.loop.size();
  gmsh::model::add("body");
  std::vector<int> points(n), lines(n);
  for (std::size_t i = 0; i < n; ++i) points[i] = gmsh::model::geo::addPoint(in.loop[i][0], in.loop[i][1], 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    lines[i] = gmsh::model::geo::addLine(points[i], points[(i + 1) % n]);
    gmsh::model::geo::mesh::setTransfiniteCurve(lines[i], 2);  // the edge as given
  }
  const int loop = gmsh::model::geo::addCurveLoop(lines);
  gmsh::model::geo::addPlaneSurface({loop});
  gmsh::model::geo::synchronize();
  const double size_scale = scale * (subdivide ? 2.0 : 1.0);
  gmsh::model::mesh::setSizeCallback(
      [&](int, int, double x, double y, double) { return size_scale * in.size(x, y); });
  gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
  gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
  gmsh::option::setNumber("Mesh.Algorithm", 6);
  gmsh::option::setNumber("Mesh.RecombinationAlgorithm", 1);
  gmsh::option::setNumber("Mesh.RecombineAll", 1);
  gmsh::option::setNumber("Mesh.SubdivisionAlgorithm", subdivide ? 1 : 0);
  gmsh::model::mesh::generate(2);

  std::vector<int> types;
  std::vector<std::vector<std::size_t>> el_tags, el_nodes;
  gmsh::model::mesh::getElements(types, el_tags, el_nodes, 2);
  if (types.size() != 1 || types[0] != 3) return false;  // a triangle left unmatched (3: 4-node quadrangles)
  out = QuadMesh{};
  std::vector<std::size_t> tags;
  std::vector<double> coord, param;
  gmsh::model::mesh::getNodes(tags, coord, param, -1, -1, false, false);  // each node once, on its own entity
  std::vector<std::size_t> order(tags.size());
  for (std::size_t i = 0; i < tags.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return tags[a] < tags[b]; });
  std::map<std::size_t, unsigned> index;
  for (std::size_t k : order) {
    if (index.count(tags[k])) continue;
    index[tags[k]] = static_cast<unsigned>(out.x.size());
    out.x.push_back({coord[3 * k], coord[3 * k + 1]});
  }
  out.loop_nodes.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::size_t> pt, lt, ln;
    std::vector<double> pc, pp;
    gmsh::model::mesh::getNodes(pt, pc, pp, 0, points[i], false, false);
    if (pt.size() != 1) throw std::runtime_error("quad mesher: a boundary point has no node");
    out.loop_nodes[i] = index.at(pt[0]);
    gmsh::model::mesh::getElementsByType(1, lt, ln, lines[i]);
    for (std::size_t k = 0; k + 1 < ln.size(); k += 2) {
      out.boundary_edges.push_back({index.at(ln[k]), index.at(ln[k + 1])});
      out.boundary_tag.push_back(in.edge_tag[i]);
    }
  }
  for (std::size_t e = 0; e < el_tags[0].size(); ++e) {
    std::array<unsigned, 4> c{};  // round the element
    for (int k = 0; k < 4; ++k) c[k] = index.at(el_nodes[0][4 * e + k]);
    double area2 = 0.0;
    for (int k = 0; k < 4; ++k) {
      const Point2& a = out.x[c[k]];
      const Point2& b = out.x[c[(k + 1) % 4]];
      area2 += a[0] * b[1] - b[0] * a[1];
    }
    if (area2 < 0.0) std::swap(c[1], c[3]);
    out.cells.push_back({c[0], c[1], c[3], c[2]});  // the cycle 0 1 2 3 in lexicographic order
    const std::array<Point2, 4> v{out.x[c[0]], out.x[c[1]], out.x[c[3]], out.x[c[2]]};
    if (!subdivide && shape_quality(v) < kMinQuality) return false;
  }
  out.subdivided = subdivide;
  return true;
}

}  // namespace

QuadMesh mesh_quadrilaterals(const QuadMesherInput& in) {
  const std::size_t n = in.loop.size();
  if (n < 4 || n % 2 != 0 || in.edge_tag.size() != n)
    throw std::invalid_argument("quad mesher: a loop of an even number of edges, one tag each");
  QuadMesh out;
  try {
    for (double scale : {1.0, 0.93, 1.07, 0.87, 1.15})
      if (try_mesh(in, scale, false, out)) return out;
    if (try_mesh(in, 1.0, true, out)) return out;
  } catch (const std::runtime_error&) {
    throw;
  } catch (const std::string& e) {  // what gmsh's API throws
    throw std::runtime_error("quad mesher: gmsh failed: " + e);
  } catch (const std::out_of_range&) {  // a node that gmsh's elements name and its nodes lack
    throw std::runtime_error("quad mesher: gmsh left an incomplete mesh: " + last_error());
  } catch (...) {
    throw std::runtime_error("quad mesher: gmsh failed: " + last_error());
  }
  throw std::runtime_error("quad mesher: gmsh left triangles even with its subdivision");
}

}  // namespace cs::fem
