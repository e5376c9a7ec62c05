#include "scenes/Simulation.hpp"

#include "contact/EffectiveProperties.hpp"
#include "contact/TimeStep.hpp"
#include "engine/LargeBlockPolicy.hpp"
#include "scenes/BeadInsertion.hpp"
#include "scenes/DrumMeshGenerator.hpp"
#include "scenes/InputError.hpp"
#include "scenes/MeshLoader.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace tumble {

TimeStepChoice choose_time_step(const Scene& scene) {
  TimeStepChoice c;
  c.rayleigh_s = std::numeric_limits<double>::infinity();
  double m_min = std::numeric_limits<double>::infinity(), r_at = 0;
  int mat_at = 0;
  for (const auto& bc : scene.classes) {
    const Material& m = scene.materials[scene.material_index(bc.material)];
    const double r = 0.5 * bc.diameter_m * (1 - bc.diameter_spread);
    c.rayleigh_s = std::min(c.rayleigh_s, rayleigh_time_step(r, m.density_kg_m3, m.shear_modulus_pa, m.poisson_ratio));
    const double mass = m.density_kg_m3 * 4.0 / 3 * M_PI * r * r * r;
    if (mass < m_min) { m_min = mass; r_at = r; mat_at = scene.material_index(bc.material); }
  }
  if (scene.time_step.fixed_s) {
    c.time_step_s = *scene.time_step.fixed_s;
    if (c.time_step_s > c.rayleigh_s && !scene.time_step.force) {
      std::ostringstream s;
      s << "time step " << c.time_step_s << " s is above the Rayleigh bound " << c.rayleigh_s
        << " s of the smallest bead (allowed: (0, " << c.rayleigh_s << "] s, or set time_step.force: true)";
      throw InputError(scene.file, 0, "time_step.fixed_s", s.str());
    }
  } else {
    c.time_step_s = scene.time_step.rayleigh_fraction * c.rayleigh_s;
  }
  // Hertz contact time of the lightest bead hitting a bead of its kind at the largest
  // expected speed (a fall across the drum).
  const double v = std::sqrt(2 * 9.81 * scene.drum.inner_diameter_m);
  const Material& m = scene.materials[mat_at];
  c.hertz_time_s = hertz_contact_time(0.5 * m_min, 0.5 * r_at, effective_youngs(m, m), v);
  if (c.time_step_s > c.hertz_time_s / 20) {
    std::ostringstream s;
    s << "time step " << c.time_step_s << " s is above 1/20 of the Hertz contact time " << c.hertz_time_s
      << " s at " << v << " m/s: fast impacts are resolved by few steps";
    c.warnings.push_back(s.str());
  }
  return c;
}

namespace {

struct DrumBodies {
  TriangleMesh shell, front, rear;
  std::vector<TriangleMesh> baffles;
};

DrumBodies drum_bodies(Scene& scene) {
  DrumBodies d;
  if (scene.drum.generate) {
    DrumMeshes m = generate_drum_meshes(*scene.drum.generate);
    d.shell = std::move(m.shell);
    d.front = std::move(m.front);
    d.rear = std::move(m.rear);
    d.baffles = std::move(m.baffles);
  } else {
    const DrumFiles& f = *scene.drum.files;
    d.shell = load_mesh(f.shell, f.metres_per_unit);
    d.front = load_mesh(f.front, f.metres_per_unit);
    d.rear = load_mesh(f.rear, f.metres_per_unit);
    if (!f.baffles.empty()) d.baffles = load_meshes(f.baffles, f.metres_per_unit);
    // Drum size from the shell: largest radius, extent along the axis.
    double r = 0, zlo = 1e300, zhi = -1e300;
    for (const auto& v : d.shell.vertices) {
      r = std::max(r, std::hypot(v.x(), v.y()));
      zlo = std::min(zlo, v.z());
      zhi = std::max(zhi, v.z());
    }
    scene.drum.inner_diameter_m = 2 * r;
    scene.drum.depth_m = zhi - zlo;
    scene.drum.baffles = static_cast<int>(d.baffles.size());
    if (std::abs(zlo + zhi) > 1e-6 * r)
      throw InputError(f.shell, 0, "drum.mesh.shell", "the shell must be centred on z = 0 (mid-plane), its z range is [" +
                                                           std::to_string(zlo) + ", " + std::to_string(zhi) + "] m");
    // The drum must be closed where beads can reach: shell + panels without gaps wider than a bead.
    const MeshReport rep = check_mesh(merge_meshes({d.shell, d.front, d.rear}, "drum"));
    double d_min = 1e300;
    for (const auto& c : scene.classes) d_min = std::min(d_min, c.diameter_m * (1 - c.diameter_spread));
    if (!rep.closed() && rep.widest_gap_m >= d_min)
      throw InputError(f.shell, 0, "drum.mesh", "shell and panels leave a gap of " + std::to_string(rep.widest_gap_m * 1e3) +
                                                    " mm, wider than the smallest bead: beads would leak");
  }
  return d;
}

}  // namespace

Simulation::Simulation(const Scene& scene, int threads) : scene_(scene) {
  use_fixed_mmap_threshold();  // large blocks go back to the system when freed (engine/LargeBlockPolicy.hpp)
  DrumBodies d = drum_bodies(scene_);
  dt_ = choose_time_step(scene_);
  warnings_ = dt_.warnings;
  counts_ = bead_counts(scene_);
  WorldSettings ws;
  ws.time_step_s = dt_.time_step_s;
  ws.model = scene_.model;
  ws.finder.skin_m = scene_.skin_m;
  ws.per_bead_skin = scene_.per_bead_skin;
  ws.max_overlap_ratio = scene_.max_overlap_ratio;
  ws.reorder_every_rebuilds = scene_.reorder_every_rebuilds;
  ws.containment = {0.5 * scene_.drum.inner_diameter_m, 0.5 * scene_.drum.depth_m};
  ws.threads = threads >= 0 ? threads : scene_.threads;
  full_gravity_ = ws.gravity_m_s2;
  world_ = std::make_unique<World>(ws, scene_.materials, scene_.pairs);
  const auto mat = [&](const std::string& n) { return scene_.material_index(n); };
  world_->add_wall({"shell", mat(scene_.drum.materials.shell), true, WallShape::TriangleMesh}, d.shell);
  world_->add_wall({"front", mat(scene_.drum.materials.front), false, WallShape::TriangleMesh}, d.front);
  world_->add_wall({"rear", mat(scene_.drum.materials.rear), false, WallShape::TriangleMesh}, d.rear);
  for (const auto& b : d.baffles) {
    const std::string name = b.name.empty() ? "baffle" : b.name;
    const int body = world_->add_wall({name, mat(scene_.drum.materials.baffles), false, WallShape::ConvexHull}, b);
    if (!world_->wall_exact_hull(body))
      warnings_.push_back("baffle '" + name + "' (" + std::to_string(b.triangles.size()) +
                          " triangles) is not a closed convex polyhedron with shared vertices: it is taken as the "
                          "convex hull of its vertices, and its contacts go through Bullet's GJK/EPA at every step (slower)");
  }
  for (const auto& b : insert_beads(scene_, d.baffles)) world_->add_bead(b);
}

Simulation::SettleResult Simulation::settle(const std::function<void()>& on_step) {
  for (;;) {
    const SettleStep s = settle_step();
    if (s.stepped && on_step) on_step();
    if (s.done || s.result.problem) return s.result;
  }
}

Simulation::SettleStep Simulation::settle_step() {
  SettleStep r;
  const SettlingSettings& s = scene_.settling;
  const double n = static_cast<double>(std::max<std::size_t>(1, world_->beads().size()));
  const auto check_every = std::max<std::int64_t>(1, static_cast<std::int64_t>(0.01 / dt_.time_step_s));
  if (world_->time() < s.max_time_s) {
    r.stepped = true;
    if (s.gravity_ramp_s > 0)  // a function of time only: a resumed settling ramps the same way
      world_->set_gravity(full_gravity_ * std::min(1.0, (world_->time() + dt_.time_step_s) / s.gravity_ramp_s));
    r.result.problem = world_->step();
    if (r.result.problem) return r;
    apply_stability_limit();
    if (world_->step_count() % check_every == 0 && world_->time() >= s.min_time_s) {
      r.result.kinetic_energy_per_bead_j = world_->diagnostics().kinetic_energy_j / n;
      r.result.converged = r.result.kinetic_energy_per_bead_j < s.kinetic_energy_per_bead_j;
    }
    if (!r.result.converged) return r;
  }
  r.done = true;
  world_->set_gravity(full_gravity_);
  r.result.kinetic_energy_per_bead_j = world_->diagnostics().kinetic_energy_j / n;
  r.result.time_s = world_->time();
  start_rotation();
  return r;
}

StepProblem Simulation::rotate_step() {
  const StepProblem p = world_->step();
  if (!p) apply_stability_limit();
  return p;
}

bool Simulation::apply_stability_limit() {
  if (!scene_.time_step.stability_limit) return false;
  // Every 0.01 s of simulated time, by the step counter (a resumed run checks at the same steps).
  const double dt = world_->settings().time_step_s;
  const auto every = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::llround(0.01 / dt)));
  if (world_->step_count() % every != 0) return false;
  const double limit = *scene_.time_step.stability_limit;
  const ContactStability st = world_->contact_stability();
  if (!(st.bound > limit)) return false;
  // 0.9: margin, so that contacts stiffening a little further do not cut it again at once.
  const double to = dt * 0.9 * limit / st.bound;
  world_->set_time_step(to);
  dt_.time_step_s = to;
  dt_.cuts.push_back({world_->time(), dt, to, st.bound, st.bead_id});
  return true;
}

void Simulation::restore(const WorldState& state, bool rotation_started, double rotation_start_s) {
  world_->import_state(state);
  dt_.time_step_s = world_->settings().time_step_s;
  rotation_started_ = rotation_started;
  rotation_start_s_ = rotation_start_s;
}

void Simulation::start_rotation() {
  DrumMotion m;
  m.speed_rpm = scene_.rotation.speed_rpm;
  m.ramp_time_s = scene_.rotation.ramp_s;
  m.start_time_s = world_->time();
  world_->set_drum_motion(m);
  if (scene_.rotation.reset_wall_history) world_->forget_wall_histories();
  rotation_started_ = true;
  rotation_start_s_ = world_->time();
}

double Simulation::end_time_s() const {
  const DurationSettings& d = scene_.duration;
  if (d.seconds) return rotation_start_s_ + *d.seconds;
  // revolutions: invert the ramp + constant angle law
  const double w = std::abs(world_->drum_motion().target_omega());
  const double angle = *d.revolutions * 2 * M_PI;
  const double ramp = scene_.rotation.ramp_s;
  const double ramp_angle = 0.5 * w * ramp;
  if (angle <= ramp_angle) return rotation_start_s_ + std::sqrt(2 * angle * ramp / w);
  return rotation_start_s_ + ramp + (angle - ramp_angle) / w;
}

Snapshot Simulation::snapshot(bool with_contacts) const {
  Snapshot s;
  const World& w = *world_;
  const BeadState& b = w.beads();
  s.scene_name = scene_.name;
  s.tumble_version = TUMBLE_VERSION;
  s.time_s = w.time();
  s.rotation_time_s = rotation_started_ ? w.time() - rotation_start_s_ : -1.0;
  s.step = w.step_count();
  s.drum.inner_diameter_m = scene_.drum.inner_diameter_m;
  s.drum.depth_m = scene_.drum.depth_m;
  s.drum.baffles = scene_.drum.baffles;
  s.drum.baffle_height_m = scene_.drum.baffle_height_m;
  s.drum.baffle_thickness_m = scene_.drum.baffle_thickness_m;
  s.drum.angle_rad = w.drum_angle() + (scene_.drum.generate ? scene_.drum.generate->baffle_first_angle_rad : 0.0);
  s.drum.speed_rpm = scene_.rotation.speed_rpm;
  for (const auto& c : scene_.classes) s.classes.push_back({c.name, c.diameter_m, c.material, c.colour});
  s.index_class = scene_.index_class;
  s.resize(b.size());
  // In id order: the engine reorders its beads for locality now and then.
  std::vector<std::size_t> by_id(b.size());
  std::iota(by_id.begin(), by_id.end(), std::size_t{0});
  std::sort(by_id.begin(), by_id.end(), [&](std::size_t p, std::size_t q) { return b.id[p] < b.id[q]; });
  for (std::size_t k = 0; k < b.size(); ++k) {
    const std::size_t i = by_id[k];
    s.id[k] = b.id[i];
    s.cls[k] = b.cls[i];
    s.radius[k] = b.radius[i];
    s.position[k] = b.x[i];
    s.velocity[k] = b.v[i];
    s.spin[k] = b.w[i];
    s.first_wall_contact_s[k] = b.first_wall_contact_s[i];
  }
  if (with_contacts) s.contacts = w.touching_bead_pairs();
  return s;
}

}  // namespace tumble
