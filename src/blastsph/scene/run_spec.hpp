#pragma once
/// \file run_spec.hpp
/// Everything a deck says, validated and with defaults filled in: the input
/// of the scene builder and of the run driver. Coordinates are stored as
/// std::vector<double> of the geometry's dimension.
#include <optional>
#include <string>
#include <vector>

#include "blastsph/io/deck_reader.hpp"
#include "blastsph/materials/material.hpp"
#include "blastsph/solver/config.hpp"

namespace blastsph {

enum class ShapeType { box, sphere, cylinder };

/// What a `cylinder_charge` shape (docs/deck.md; scene/cylinder_charge.hpp)
/// was given and derived; the shape itself is stored as a cylinder.
struct ChargeSpec {
  double mass = 0.0;          ///< nominal mass rho pi d^2 l / 4 [kg]
  double diameter = 0.0, length = 0.0;
  double phi = 0.0, theta = 0.0;  ///< zenith, azimuth [deg]
  double delta_bottom = 0.0;  ///< bottom clearance above the sensor plane [m]
  double delta_det = 0.0;     ///< centre height above the sensor plane [m]
  std::vector<double> sensor_center;  ///< the point of the sensor plane under the charge (before e_x, e_y)
};

struct ShapeSpec {
  ShapeType type = ShapeType::box;
  int material = 0;
  std::vector<double> min, max;       // box
  std::vector<double> center;         // sphere, cylinder
  std::vector<double> axis;           // cylinder (unit)
  double radius = 0.0, length = 0.0;  // sphere, cylinder
  std::vector<double> half;           // sphere: keep (x - center) . half >= 0 only (empty: whole)
  double spacing = 0.0;               // lattice spacing after --scale
  double density = 0.0;
  std::optional<double> pressure, internal_energy;
  std::vector<double> velocity;
  std::optional<io::DeckTable> table;  // for error messages at build time
  std::optional<ChargeSpec> charge;    // type = "cylinder_charge"
};

struct EnergyDepositSpec {
  std::vector<double> center;
  double radius = 0.0;
  double energy = 0.0;
  std::optional<io::DeckTable> table;
};

/// One detonator (docs/theory/materials.md 3): point (position), plane (point, normal),
/// line (start, end); fired at `time`.
struct DetonatorSpec {
  enum class Type { point, plane, line } type = Type::point;
  std::vector<double> a, b;  // point: a; plane: a = point, b = normal; line: a, b
  double t0 = 0.0;
};

/// A symmetry plane x_axis = position (mirror ghost particles): a free-slip
/// rigid wall, or the cut plane of a symmetric model (octant, half).
struct SymmetryPlaneSpec {
  int axis = 0;
  double position = 0.0;
  int side = +1;  ///< +1: the material lies at x_axis >= position; -1: below
};

/// The rigid wall / sensor plate ([wall], docs/deck.md; docs/theory/sensor.md):
/// a rectangle centred on `center`, normal along coordinate `axis` pointing
/// to the material side (`side` = +1: towards +axis), extents `size` along
/// the two other axes (in increasing order: for a normal along z, x then y),
/// split into nx x ny sensor cells.
struct WallSpec {
  std::vector<double> center;
  int axis = 2;
  int side = +1;
  int tangent[2] = {0, 1};     ///< the two in-plane coordinates
  double size[2] = {0.0, 0.0};
  double thickness = 0.0;      ///< crossings less than this behind the plane are put back [m]
  int nx = 1, ny = 1;
  /// Cell pressures from each particle's push spread over its kernel
  /// footprint (true, `map = "footprint"`) or put into the cell it projects
  /// into (`map = "cell"`); docs/theory/sensor.md 3.1.
  bool footprint_map = true;
  /// End condition (docs/deck.md 22): the run stops once the total force has
  /// peaked and fallen below this fraction of its peak; 0 = off.
  double end_force_fraction = 0.0;
};

/// A point gauge (docs/theory/sph.md 14): pressure at a fixed position by kernel-
/// normalised interpolation from one material (or all when material < 0).
struct GaugeSpec {
  std::string name;
  std::vector<double> position;
  int material = -1;
  double p_ambient = 0.0;  ///< for the positive-phase impulse [Pa]
};

/// A [[images]] entry: PNG pictures of one scalar particle field at given
/// times (docs/deck.md, section 19).
struct ImageSpec {
  std::string field;                 ///< scalar field, or velocity_magnitude / acceleration_magnitude
  std::vector<double> times;         ///< simulated times [s], increasing
  bool auto_range = true;
  double range_min = 0.0, range_max = 0.0;
  std::string colormap = "viridis";  ///< matplotlib name
  bool has_region = false;
  std::vector<double> region_min, region_max;  ///< in the drawn plane [m] (1 number each in 1d)
  std::string units = "mm";          ///< "mm" or "m" for the axes
  std::string name;                  ///< file stem: images/<name>_<k>.png
  int material = -1;                 ///< draw only this deck material (-1: all)
  std::optional<io::DeckTable> table;  ///< for errors found when the particles exist
};

struct OutputSpec {
  double interval = 0.0;              ///< simulated seconds between snapshots
  std::vector<std::string> fields;    ///< particle fields written to VTU
  bool vtu = true;
  bool plots = true;                  ///< PNG plots of the records at the end (docs/deck.md 8)
  double progress_interval = 2.0;     ///< wall seconds between progress lines
  double checkpoint_every = 0.0;       ///< simulated seconds between checkpoints; 0: none (docs/checkpoint.md)
  double checkpoint_every_wall_s = 0.0;  ///< wall seconds between checkpoints; 0: none
};

struct RunSpec {
  std::string deck_file;
  std::string title;
  std::string geometry;               ///< 1d, 2d, rz, 3d
  int dim = 3;
  double scale = 1.0;
  std::vector<double> domain_min, domain_max;
  std::vector<Material> materials;
  std::vector<ShapeSpec> shapes;
  std::vector<EnergyDepositSpec> deposits;
  std::vector<DetonatorSpec> detonators;
  std::vector<SymmetryPlaneSpec> symmetry_planes;
  std::optional<WallSpec> wall;
  std::vector<GaugeSpec> gauges;
  std::vector<ImageSpec> images;
  NumericsConfig numerics;
  OutputSpec output;
};

/// Parse and validate a deck; throws io::DeckError (file, line, column, key).
/// `scale` multiplies the number of particles per unit length (README.md, "Running a case").
struct ParsedDeck {
  RunSpec spec;
  io::Deck deck;
};
ParsedDeck load_run_spec(const std::string& path, double scale = 1.0);
ParsedDeck parse_run_spec(const std::string& text, const std::string& file_name, double scale = 1.0);

/// Index of the [[materials]] entry called `name` (names are unique); an
/// unknown name is an error on key `key` of table t (scene/deck_schema.cpp).
int material_by_name(const io::DeckTable& t, const char* key, const RunSpec& spec, const std::string& name);

/// [[gauges]] and [[gauge_arcs]] (scene/gauge_deck.cpp); needs the materials.
void parse_gauges(const io::DeckTable& root, RunSpec& spec);

/// [[images]] (scene/image_deck.cpp); needs [numerics].t_end.
void parse_images(const io::DeckTable& root, RunSpec& spec);

/// Names [[images]].field accepts beside the scalar particle fields.
inline bool is_magnitude_field(const std::string& f) {
  return f == "velocity_magnitude" || f == "acceleration_magnitude";
}

/// Materials table (scene/material_deck.cpp).
std::vector<Material> parse_materials(const io::DeckTable& root, double alpha, double beta);

}  // namespace blastsph
