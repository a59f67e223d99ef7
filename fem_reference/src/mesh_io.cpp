// The deal.II part of the FEM reference solver: the one translation unit that
// includes deal.II headers (they are heavy to compile; see DESIGN.md).
//
// What deal.II does here, in the order of a tutorial program's run():
//   1. make_grid(): the particle (an O-grid disc, or its right half on the
//      axis) and the substrate (a tensor-product rectangle graded away from the
//      impact zone) are built as vertex and cell lists and handed to one
//      Triangulation<2>::create_triangulation(). The two bodies share no
//      vertex: they are separate components of one conforming triangulation,
//      told apart by material id (0 particle, 1 substrate). We do not use
//      GridGenerator::merge_triangulations(), which would glue vertices closer
//      than its tolerance; building the lists ourselves keeps the initial gap
//      (0.25 µm against elements of ~1 µm) exact and the bodies apart.
//   2. set_boundary_ids(): contact surfaces, base, sides and the symmetry axis.
//   3. setup_dofs(): FESystem(FE_Q(1), 2) on a DoFHandler gives the nodal
//      DoF numbering of the displacement/velocity field; the explicit loop
//      works on vertex-indexed arrays and maps to DoFs for output.
//   4. write_frame(): the triangulation's vertices are moved to the current
//      (updated-Lagrangian) positions and DataOut writes HDF5 + XDMF.
#include "mesh_io.hpp"

#include <deal.II/base/mpi.h>
#include <deal.II/base/point.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/data_out.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <stdexcept>
#include <string>
#include <system_error>

namespace cs::fem::internal {

namespace {

using dealii::Point;

/// Node coordinates of a 1D graded line from 0 to `length`: cells of size h0
/// up to `fine`, then sizes growing by `ratio`, the growing ones scaled so that
/// the last node lands on `length`.
std::vector<double> graded_line(double length, double h0, double fine, double ratio) {
  std::vector<double> nodes{0.0};
  fine = std::clamp(fine, std::min(h0, length), length);
  ratio = std::max(ratio, 1.0);
  const int n_fine = std::max(1, static_cast<int>(std::ceil(fine / h0 - 1e-9)));
  const double hf = fine / n_fine;
  for (int i = 1; i <= n_fine; ++i) nodes.push_back(i * hf);
  const double rest = length - fine;
  if (rest > 1e-12 * length) {
    std::vector<double> sizes;
    double sum = 0.0, h = hf;
    while (sum < rest && sizes.size() < 100000) {
      h *= ratio;
      sizes.push_back(h);
      sum += h;
    }
    // Scale so the sizes add up to `rest`; drop the last one if that gives a
    // closer fit (never grow a cell beyond ratio × its neighbour by much).
    if (sizes.size() > 1 && sum - rest > 0.5 * sizes.back()) {
      sum -= sizes.back();
      sizes.pop_back();
    }
    double x = fine;
    for (double s : sizes) {
      x += s * rest / sum;
      nodes.push_back(x);
    }
    nodes.back() = length;
  }
  return nodes;
}

/// Collects vertices and cells of one body, merging coincident vertices of
/// the body's sub-blocks (never those of another body).
class BodyBuilder {
public:
  BodyBuilder(std::vector<Point<2>>& vertices, std::vector<dealii::CellData<2>>& cells, int body,
              double quantum)
      : vertices_(vertices), cells_(cells), body_(body), quantum_(quantum) {}

  unsigned vertex(double x, double y) {
    const auto key = std::make_pair(std::llround(x / quantum_), std::llround(y / quantum_));
    auto it = index_.find(key);
    if (it != index_.end()) return it->second;
    const auto id = static_cast<unsigned>(vertices_.size());
    vertices_.emplace_back(x, y);
    index_.emplace(key, id);
    return id;
  }

  /// A quadrilateral from its vertices in lexicographic order (deal.II's
  /// ordering: (0,0), (1,0), (0,1), (1,1)); flipped if it is clockwise.
  void cell(unsigned v0, unsigned v1, unsigned v2, unsigned v3) {
    const Point<2>& p0 = vertices_[v0];
    const Point<2>& p1 = vertices_[v1];
    const Point<2>& p2 = vertices_[v2];
    const Point<2>& p3 = vertices_[v3];
    const dealii::Tensor<1, 2> dxi = (p1 - p0) + (p3 - p2);
    const dealii::Tensor<1, 2> deta = (p2 - p0) + (p3 - p1);
    const double det = dxi[0] * deta[1] - dxi[1] * deta[0];
    dealii::CellData<2> c;
    c.vertices = {v0, v1, v2, v3};
    if (det < 0.0) std::swap(c.vertices[1], c.vertices[2]);
    c.material_id = static_cast<dealii::types::material_id>(body_);
    cells_.push_back(c);
  }

private:
  std::vector<Point<2>>& vertices_;
  std::vector<dealii::CellData<2>>& cells_;
  int body_;
  double quantum_;
  std::map<std::pair<long long, long long>, unsigned> index_;
};

/// O-grid disc of radius R about `centre` with about n elements across its
/// diameter: a central square of nc × nc cells and four curved blocks of
/// nc × m cells. `half`: only the part x ≥ centre.x (the axisymmetric
/// half-disc, nc even so that the axis is a grid line).
void make_disc(BodyBuilder& b, Point<2> centre, double R, int n, bool half) {
  int nc = std::max(2, static_cast<int>(std::lround(0.59 * n)));
  if (nc % 2) ++nc;
  const int m = std::max(1, static_cast<int>(std::lround(0.5 * (n - nc))));
  const double a = 0.55 * R;  // half-side of the central square (its corners at 0.78 R)
  const double pi = dealii::numbers::PI;
  auto keep = [&](double xc) { return !half || xc > centre[0] + 1e-9 * R; };
  auto snap = [&](double x) { return (half && std::abs(x - centre[0]) < 1e-9 * R) ? centre[0] : x; };

  // Central square.
  {
    std::vector<unsigned> id((nc + 1) * (nc + 1));
    for (int j = 0; j <= nc; ++j)
      for (int i = 0; i <= nc; ++i)
        id[j * (nc + 1) + i] =
            b.vertex(snap(centre[0] - a + 2 * a * i / nc), centre[1] - a + 2 * a * j / nc);
    for (int j = 0; j < nc; ++j)
      for (int i = 0; i < nc; ++i) {
        const double xc = centre[0] - a + 2 * a * (i + 0.5) / nc;
        if (!keep(xc)) continue;
        b.cell(id[j * (nc + 1) + i], id[j * (nc + 1) + i + 1], id[(j + 1) * (nc + 1) + i],
               id[(j + 1) * (nc + 1) + i + 1]);
      }
  }
  // Four curved blocks: block k is the right one rotated by k·90°. Radial
  // parameter t ∈ [0, 1] blends linearly from the square's side to the arc.
  for (int k = 0; k < 4; ++k) {
    const double ck = std::cos(k * pi / 2), sk = std::sin(k * pi / 2);
    auto point = [&](int i, int j) {
      const double t = static_cast<double>(i) / m;
      const double s = -1.0 + 2.0 * j / nc;
      const double xi = a, yi = a * s;
      const double xo = R * std::cos(s * pi / 4), yo = R * std::sin(s * pi / 4);
      const double x = (1 - t) * xi + t * xo, y = (1 - t) * yi + t * yo;
      return Point<2>(centre[0] + ck * x - sk * y, centre[1] + sk * x + ck * y);
    };
    std::vector<unsigned> id((m + 1) * (nc + 1));
    std::vector<Point<2>> pts((m + 1) * (nc + 1));
    for (int j = 0; j <= nc; ++j)
      for (int i = 0; i <= m; ++i) {
        const Point<2> p = point(i, j);
        pts[j * (m + 1) + i] = p;
        if (keep(p[0]) || std::abs(p[0] - centre[0]) < 1e-9 * R)
          id[j * (m + 1) + i] = b.vertex(snap(p[0]), p[1]);
      }
    for (int j = 0; j < nc; ++j)
      for (int i = 0; i < m; ++i) {
        const double xc = 0.25 * (pts[j * (m + 1) + i][0] + pts[j * (m + 1) + i + 1][0] +
                                  pts[(j + 1) * (m + 1) + i][0] + pts[(j + 1) * (m + 1) + i + 1][0]);
        if (!keep(xc)) continue;
        b.cell(id[j * (m + 1) + i], id[j * (m + 1) + i + 1], id[(j + 1) * (m + 1) + i],
               id[(j + 1) * (m + 1) + i + 1]);
      }
  }
}

/// Structured rectangle with the given node lines.
void make_rectangle(BodyBuilder& b, const std::vector<double>& xs, const std::vector<double>& ys) {
  const std::size_t nx = xs.size(), ny = ys.size();
  std::vector<unsigned> id(nx * ny);
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) id[j * nx + i] = b.vertex(xs[i], ys[j]);
  for (std::size_t j = 0; j + 1 < ny; ++j)
    for (std::size_t i = 0; i + 1 < nx; ++i)
      b.cell(id[j * nx + i], id[j * nx + i + 1], id[(j + 1) * nx + i], id[(j + 1) * nx + i + 1]);
}

std::vector<double> uniform_line(double a, double b, int n) {
  std::vector<double> v(n + 1);
  for (int i = 0; i <= n; ++i) v[i] = a + (b - a) * i / n;
  return v;
}

/// The half-disc leaves vertices of the left half unused; a Triangulation
/// must not have any.
void remove_unused_vertices(std::vector<Point<2>>& vertices, std::vector<dealii::CellData<2>>& cells) {
  std::vector<unsigned> new_index(vertices.size(), ~0u);
  for (const auto& c : cells)
    for (unsigned v : c.vertices) new_index[v] = 0;
  unsigned n = 0;
  for (std::size_t i = 0; i < vertices.size(); ++i)
    if (new_index[i] == 0) {
      new_index[i] = n;
      vertices[n++] = vertices[i];
    }
  vertices.resize(n);
  for (auto& c : cells)
    for (unsigned& v : c.vertices) v = new_index[v];
}

/// MPI must be up for DataOut's HDF5 writer. csbench (or mpirun) normally
/// initialises it; a plain process (a test, a library user) gets a singleton
/// MPI initialised here once and finalised at exit.
void ensure_mpi() {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (initialised) return;
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  std::atexit([] {
    int finalised = 0;
    MPI_Finalized(&finalised);
    if (!finalised) MPI_Finalize();
  });
}

}  // namespace

struct MeshIo::Impl {
  dealii::Triangulation<2> triangulation;
  dealii::FESystem<2> fe{dealii::FE_Q<2>(1), 2};
  std::unique_ptr<dealii::DoFHandler<2>> dofs;  // remade with each new mesh (replace())
  FlatMesh flat;
  std::vector<dealii::XDMFEntry> xdmf_entries;
  std::vector<double> times;  // of the frames written (frame k is frame_file(k))

  static std::string frame_file(std::size_t k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04zu.h5", k);
    return name;
  }

  Impl(const Problem& p, const BlockLayout& layout)
      : dofs(std::make_unique<dealii::DoFHandler<2>>(triangulation)) {
    make_grid(p, layout);
    set_boundary_ids(p, layout);
    setup_dofs();
    extract_flat_mesh(p);
  }

  // Step 1: vertex and cell lists of both bodies, one Triangulation.
  void make_grid(const Problem& p, const BlockLayout& layout) {
    std::vector<Point<2>> vertices;
    std::vector<dealii::CellData<2>> cells;
    const bool axi = p.geometry == deck::Geometry::axisymmetric;
    if (layout.blocks.empty()) {
      const double D = p.particle_diameter, R = 0.5 * D;
      const double h0 = D / p.resolution;
      {
        BodyBuilder b(vertices, cells, 0, 1e-6 * h0);
        if (p.rod) {
          // A rod of resolution × round(height/h0) square elements (the
          // half x ≥ 0 in axisymmetry), its lower face `gap` above y = 0.
          const int nx = axi ? std::max(1, p.resolution / 2) : p.resolution;
          const int ny = std::max(1, static_cast<int>(std::lround(p.particle_height / h0)));
          make_rectangle(b, uniform_line(axi ? 0.0 : -R, R, nx),
                         uniform_line(p.gap, p.gap + p.particle_height, ny));
        } else {
          make_disc(b, Point<2>(0.0, p.gap + R), R, p.resolution, axi);
        }
      }
      {
        BodyBuilder b(vertices, cells, 1, 1e-6 * h0);
        // FemOptions leaves the fine zone at 0 = "scale with the particle".
        const double fine_x = p.options.fine_zone_half_width > 0.0 ? p.options.fine_zone_half_width : 0.8 * D;
        const double fine_y = p.options.fine_zone_depth > 0.0 ? p.options.fine_zone_depth : 0.5 * D;
        const auto right = graded_line(0.5 * p.substrate_width, h0, fine_x, p.options.grading);
        std::vector<double> xs;
        if (!axi)
          for (auto it = right.rbegin(); it != right.rend(); ++it)
            if (*it > 0.0) xs.push_back(-*it);
        xs.insert(xs.end(), right.begin(), right.end());
        const auto down =
            graded_line(p.substrate_depth, h0, fine_y, p.options.grading);
        std::vector<double> ys;
        for (auto it = down.rbegin(); it != down.rend(); ++it) ys.push_back(-*it);
        make_rectangle(b, xs, ys);
      }
    } else {
      for (const Block& blk : layout.blocks) {
        BodyBuilder b(vertices, cells, blk.body, 1e-6 * std::min((blk.x1 - blk.x0) / blk.nx,
                                                                  (blk.y1 - blk.y0) / blk.ny));
        make_rectangle(b, uniform_line(blk.x0, blk.x1, blk.nx), uniform_line(blk.y0, blk.y1, blk.ny));
      }
    }
    remove_unused_vertices(vertices, cells);
    triangulation.create_triangulation(vertices, cells, dealii::SubCellData());
  }

  // Step 2: boundary ids from the face centres.
  void set_boundary_ids(const Problem& p, const BlockLayout& layout) {
    const bool axi = p.geometry == deck::Geometry::axisymmetric;
    const double tol = 1e-6 * p.particle_diameter / std::max(1, p.resolution);
    for (const auto& cell : triangulation.active_cell_iterators())
      for (const unsigned f : cell->face_indices()) {
        if (!cell->face(f)->at_boundary()) continue;
        const Point<2> c = cell->face(f)->center();
        const int body = cell->material_id();
        unsigned id = other;
        if (axi && std::abs(c[0]) < tol)
          id = symmetry_axis;
        else if (!layout.blocks.empty())
          id = body == 0 ? particle_surface : substrate_surface;
        else if (body == 0)
          id = particle_surface;
        else if (std::abs(c[1]) < tol)
          id = substrate_surface;
        else if (std::abs(c[1] + p.substrate_depth) < tol)
          id = substrate_base;
        else
          id = substrate_side;
        cell->face(f)->set_boundary_id(static_cast<dealii::types::boundary_id>(id));
      }
  }

  /// A cell's vertex indices; its vertices' DoFs (x, y) noted in flat.dofs.
  std::array<unsigned, 4> cell_vertices_and_dofs(const dealii::DoFHandler<2>::active_cell_iterator& cell) {
    std::array<unsigned, 4> v{};
    for (unsigned i = 0; i < 4; ++i) {
      v[i] = cell->vertex_index(i);
      flat.dofs[v[i]] = {static_cast<unsigned>(cell->vertex_dof_index(i, 0)),
                         static_cast<unsigned>(cell->vertex_dof_index(i, 1))};
    }
    return v;
  }

  // Step 3: the nodal DoFs of the vector-valued Q1 field.
  void setup_dofs() { dofs->distribute_dofs(fe); }

  void extract_flat_mesh(const Problem& p) {
    const auto& verts = triangulation.get_vertices();
    flat.x.resize(verts.size());
    for (std::size_t i = 0; i < verts.size(); ++i) flat.x[i] = {verts[i][0], verts[i][1]};
    flat.dofs.assign(verts.size(), {0u, 0u});
    std::vector<char> is_base(verts.size(), 0), is_side(verts.size(), 0), is_axis(verts.size(), 0);
    for (const auto& cell : dofs->active_cell_iterators()) {
      const std::array<unsigned, 4> v = cell_vertices_and_dofs(cell);
      flat.cells.push_back(v);
      flat.cell_body.push_back(cell->material_id());
      const Point<2> cc = cell->center();
      for (const unsigned f : cell->face_indices()) {
        if (!cell->face(f)->at_boundary()) continue;
        const unsigned id = cell->face(f)->boundary_id();
        unsigned a = cell->face(f)->vertex_index(0), b = cell->face(f)->vertex_index(1);
        if (id == particle_surface || id == substrate_surface) {
          // Orient (a, b) so that (t_y, −t_x) points away from the cell.
          const double tx = verts[b][0] - verts[a][0], ty = verts[b][1] - verts[a][1];
          const double nx = ty, ny = -tx;
          if ((cc[0] - verts[a][0]) * nx + (cc[1] - verts[a][1]) * ny > 0.0) std::swap(a, b);
          flat.segments[id == particle_surface ? 0 : 1].push_back({a, b});
        }
        char* mark = id == substrate_base ? is_base.data()
                     : id == substrate_side ? is_side.data()
                     : id == symmetry_axis  ? is_axis.data()
                                            : nullptr;
        if (mark) mark[a] = mark[b] = 1;
      }
    }
    double xmin = 1e300;
    for (const auto& x : flat.x) xmin = std::min(xmin, x[0]);
    const double tol = 1e-6 * p.particle_diameter / std::max(1, p.resolution);
    for (unsigned i = 0; i < verts.size(); ++i) {
      if (is_base[i]) flat.base_nodes.push_back(i);
      if (is_side[i]) flat.side_nodes.push_back(i);
      if (is_axis[i]) flat.axis_nodes.push_back(i);
      if (std::abs(flat.x[i][0] - xmin) < tol) flat.left_nodes.push_back(i);
    }
  }

  // A new mesh (the remesh): built at the current positions x_now, where
  // every cell is valid; `in` carries the reference positions, the bodies,
  // surfaces and node lists. deal.II orders each cell's vertices
  // consistently with its neighbours' (GridTools::consistently_order_cells),
  // so the cells come back rotated; origin[c] says from where.
  std::vector<CellOrigin> replace(const FlatMesh& in, const std::vector<std::array<double, 2>>& x_now) {
    std::vector<Point<2>> vertices(x_now.size());
    for (std::size_t i = 0; i < x_now.size(); ++i) vertices[i] = Point<2>(x_now[i][0], x_now[i][1]);
    std::vector<dealii::CellData<2>> cells(in.cells.size());
    for (std::size_t c = 0; c < in.cells.size(); ++c) {
      for (unsigned k = 0; k < 4; ++k) cells[c].vertices[k] = in.cells[c][k];
      cells[c].material_id = static_cast<dealii::types::material_id>(in.cell_body[c]);
    }
    dealii::GridTools::consistently_order_cells(cells);
    dofs.reset();  // it subscribes to the triangulation
    triangulation.clear();
    triangulation.create_triangulation(vertices, cells, dealii::SubCellData());
    dofs = std::make_unique<dealii::DoFHandler<2>>(triangulation);
    dofs->distribute_dofs(fe);
    std::map<std::array<unsigned, 4>, std::size_t> input;  // sorted vertices → input cell
    for (std::size_t c = 0; c < in.cells.size(); ++c) {
      std::array<unsigned, 4> key = in.cells[c];
      std::sort(key.begin(), key.end());
      input[key] = c;
    }
    flat = in;
    flat.cells.clear(), flat.cell_body.clear();
    flat.dofs.assign(vertices.size(), {0u, 0u});
    std::vector<CellOrigin> origin;
    for (const auto& cell : dofs->active_cell_iterators()) {
      const std::array<unsigned, 4> v = cell_vertices_and_dofs(cell);
      std::array<unsigned, 4> key = v;
      std::sort(key.begin(), key.end());
      CellOrigin o;
      o.input = input.at(key);
      for (int k = 0; k < 4; ++k)
        for (int j = 0; j < 4; ++j)
          if (in.cells[o.input][j] == v[k]) o.vertex[k] = j;
      origin.push_back(o);
      flat.cells.push_back(v);
      flat.cell_body.push_back(cell->material_id());
    }
    return origin;
  }

  // Step 4: a frame of the deformed mesh.
  void write_frame(const std::filesystem::path& dir, double time,
                   const std::vector<std::array<double, 2>>& x,
                   const std::vector<std::array<double, 2>>& v,
                   const std::vector<CellField>& fields) {
    ensure_mpi();
    for (const auto& cell : triangulation.active_cell_iterators())
      for (unsigned i = 0; i < 4; ++i) {
        const auto& xi = x[cell->vertex_index(i)];
        cell->vertex(i) = Point<2>(xi[0], xi[1]);
      }
    dealii::Vector<double> velocity(dofs->n_dofs());
    for (std::size_t n = 0; n < v.size(); ++n) {
      velocity[flat.dofs[n][0]] = v[n][0];
      velocity[flat.dofs[n][1]] = v[n][1];  // NOLINT
    }
    dealii::DataOut<2> data_out;
    data_out.attach_dof_handler(*dofs);
    const std::vector<dealii::DataComponentInterpretation::DataComponentInterpretation> vector_part(
        2, dealii::DataComponentInterpretation::component_is_part_of_vector);
    data_out.add_data_vector(velocity, std::vector<std::string>(2, "velocity"),
                             dealii::DataOut<2>::type_dof_data, vector_part);
    std::vector<dealii::Vector<double>> cell_data(fields.size());
    for (std::size_t k = 0; k < fields.size(); ++k) {
      cell_data[k].reinit(triangulation.n_active_cells());
      for (std::size_t c = 0; c < fields[k].values.size(); ++c) cell_data[k][static_cast<unsigned>(c)] = fields[k].values[c];
      data_out.add_data_vector(cell_data[k], fields[k].name, dealii::DataOut<2>::type_cell_data);
    }
    data_out.build_patches();

    // Vertices are not merged across cells, so that the cell fields stay
    // piecewise constant (with merging, a shared vertex would carry the value
    // of one of its cells only).
    dealii::DataOutBase::DataOutFilter filter(dealii::DataOutBase::DataOutFilterFlags(false, true));
    data_out.write_filtered_data(filter);
    // Frames without an entry are those kept by a restart (resume_frames).
    // The mesh and the fields are the same in every frame (eroded cells stay,
    // flagged), so their entries are made with this frame's filter.
    for (std::size_t k = xdmf_entries.size(); k < times.size(); ++k)
      xdmf_entries.push_back(data_out.create_xdmf_entry(filter, frame_file(k), times[k], MPI_COMM_SELF));
    const std::string name = frame_file(times.size());
    data_out.write_hdf5_parallel(filter, (dir / name).string(), MPI_COMM_SELF);
    times.push_back(time);
    xdmf_entries.push_back(data_out.create_xdmf_entry(filter, name, time, MPI_COMM_SELF));
    data_out.write_xdmf_file(xdmf_entries, (dir / "frames.xdmf").string(), MPI_COMM_SELF);
  }
};

MeshIo::MeshIo(const Problem& problem, const BlockLayout& layout)
    : impl_(std::make_unique<Impl>(problem, layout)) {}
MeshIo::~MeshIo() = default;
const FlatMesh& MeshIo::mesh() const { return impl_->flat; }
const std::vector<double>& MeshIo::frame_times() const { return impl_->times; }

void MeshIo::resume_frames(const std::filesystem::path& dir, const std::vector<double>& times) {
  impl_->times = times;
  impl_->xdmf_entries.clear();
  std::error_code ignored;
  for (std::size_t k = times.size(); std::filesystem::exists(dir / Impl::frame_file(k)); ++k)
    std::filesystem::remove(dir / Impl::frame_file(k), ignored);
}

std::vector<CellOrigin> MeshIo::replace(const FlatMesh& mesh, const std::vector<std::array<double, 2>>& x_now) {
  return impl_->replace(mesh, x_now);
}

void MeshIo::write_frame(const std::filesystem::path& dir, double time,
                         const std::vector<std::array<double, 2>>& x,
                         const std::vector<std::array<double, 2>>& v,
                         const std::vector<CellField>& fields) {
  impl_->write_frame(dir, time, x, v, fields);
}

}  // namespace cs::fem::internal
