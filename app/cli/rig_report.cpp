#include "rig_report.h"

#include <base/atomic_file.h>

namespace posable::cli {

nlohmann::json rig_report(const std::string& input, const scene::Model& model,
                          const rigging::PreparationReport& p, const rigging::RigReport& r,
                          const PhaseTimes& times, const std::vector<std::string>& warnings) {
  nlohmann::json joints = nlohmann::json::array();
  for (const scene::Joint& j : model.skeleton.joints) {
    joints.push_back({{"name", j.name},
                      {"parent", j.parent},
                      {"position", {j.rest_position.x, j.rest_position.y, j.rest_position.z}},
                      {"radius", j.radius}});
  }
  return {
      {"input", input},
      {"counts",
       {{"meshes", model.meshes.size()},
        {"vertices", model.vertex_count()},
        {"triangles", model.triangle_count()},
        {"requested_handles", r.requested_handles},
        {"handles", r.handles},
        {"roots", r.roots}}},
      {"preparation",
       {{"welded_vertices", p.welded_vertices},
        {"triangles", p.triangles},
        {"degenerate_triangles_dropped", p.degenerate_triangles},
        {"duplicate_triangles_dropped", p.duplicate_triangles},
        {"unreferenced_vertices", p.unreferenced_vertices},
        {"non_manifold_edges", p.non_manifold_edges},
        {"boundary_edges", p.boundary_edges},
        {"parts", p.parts},
        {"bridges", p.bridges},
        {"groups", p.groups},
        {"scale", p.scale}}},
      {"joints", joints},
      {"seconds",
       {{"preprocessing", times.preprocessing},
        {"rig_generation", times.rig_generation},
        {"skinning", times.skinning},
        {"post_processing", times.post_processing},
        {"total", times.total > 0.0 ? times.total
                                    : times.preprocessing + times.rig_generation + times.skinning +
                                          times.post_processing}}},
      {"phases",
       {{"load", times.load},
        {"prepare", p.prepare_seconds},
        {"ray_scene", p.scene_seconds},
        {"inner_widths", p.width_seconds},
        {"collapse_history", p.collapse_seconds},
        {"heat_analysis", p.solver_seconds},
        {"rig_generation", r.rig_seconds},
        {"nearest_bones", r.nearest_seconds},
        {"heat_factor", r.factor_seconds},
        {"heat_solve", r.solve_seconds},
        {"skin", r.post_seconds},
        {"save", times.save},
        {"threads", r.threads}}},
      {"weights",
       {{"max_sum_error_before_normalizing", r.weights.max_sum_error},
        {"most_negative_before_clamping", r.weights.min_weight},
        {"influences_per_vertex", 8},
        {"max_dropped_by_influence_limit", r.weights.max_dropped},
        {"mean_dropped_by_influence_limit", r.weights.mean_dropped},
        {"max_cut_as_stray_islands", r.weights.max_cut_as_islands},
        {"mean_cut_as_stray_islands", r.weights.mean_cut_as_islands},
        {"vertices_with_more_than_4", r.weights.vertices_with_more_than_4},
        {"vertices_with_more_than_8", r.weights.vertices_over_limit},
        {"reached_along_surface_vertices", r.weights.reached_vertices},
        {"unseen_vertices", r.weights.unseen_vertices},
        {"unseen_parts", r.weights.unseen_parts}}},
      {"notes", r.notes},
      {"import_warnings", warnings},
  };
}

std::string write_file_atomically(const std::string& path, const std::string& text) {
  return write_file_atomic(path, text).message();
}

}  // namespace posable::cli
