#include <editor/editing_session.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <utility>

#include <ar/hit_test.h>
#include <editor/pose_transfer.h>
#include <scene/export.h>
#include <scene/import.h>
#include <scene/pose.h>

namespace posable::editor {
namespace {

constexpr float default_size_metres = 0.25f;  // a model's largest side when first placed
constexpr const char* committed_file = "committed.glb";

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

struct EditingSession::Job {
  std::shared_ptr<const scene::Model> base;
  std::shared_ptr<const ModelRigger> rigger;  // null: build it first
  int handles = 0;
};

struct EditingSession::Done {
  std::shared_ptr<const scene::Model> base;
  std::shared_ptr<const ModelRigger> rigger;
  std::shared_ptr<const scene::Model> model;  // rigged; null on failure or cancel
  rigging::RigReport report;
  double prepare_seconds = 0.0;
  bool built_rigger = false;
  std::string error;
  bool cancelled = false;
};

struct EditingSession::Shared {
  std::atomic<double> progress{0.0};
  std::atomic<int> phase{static_cast<int>(RigPhase::None)};
  std::mutex mutex;
  std::optional<Done> done;  // set once by the worker, taken by poll()
};

EditingSession::EditingSession() = default;

EditingSession::~EditingSession() {
  if (worker_.joinable()) worker_.request_stop();
  for (std::jthread& t : retired_) t.request_stop();
  // The jthreads join as they are destroyed.
}

void EditingSession::retire_worker() {
  if (!worker_.joinable()) return;
  worker_.request_stop();
  retired_.push_back(std::move(worker_));
  retired_shared_.push_back(std::move(shared_));
  worker_ = std::jthread();
}

std::string EditingSession::load_model(const std::string& path, int handles) {
  scene::LoadResult loaded = scene::load_model(path);
  if (!loaded.ok()) return loaded.error;
  if (loaded.model.vertex_count() == 0 || loaded.model.triangle_count() == 0) {
    return path + ": the model has no triangles";
  }
  loaded.model.skeleton.joints.clear();
  for (scene::Mesh& mesh : loaded.model.meshes) {
    mesh.joints.clear();
    mesh.weights.clear();
  }
  retire_worker();
  pending_handles_ = 0;
  base_ = std::make_shared<const scene::Model>(std::move(loaded.model));
  model_ = base_;
  rigger_.reset();
  model_path_ = path;
  committed_ = false;
  committed_written_to_.clear();
  restored_pose_.reset();
  ++model_version_;
  (void)poser_.set_rig({}, {});
  base_point_ = base_centre(*base_);
  placement_ = Placement{};
  placement_.scale = fit_scale(*base_, default_size_metres);
  handles_ = std::max(1, handles);
  status_ = RigStatus{};
  status_.requested_handles = handles_;
  start_job(handles_);
  return {};
}

void EditingSession::start_job(int handles) {
  Job job{base_, rigger_, handles};
  shared_ = std::make_shared<Shared>();
  shared_->phase = static_cast<int>(rigger_ ? RigPhase::Rigging : RigPhase::Preparing);
  status_.phase = rigger_ ? RigPhase::Rigging : RigPhase::Preparing;
  status_.requested_handles = handles;
  status_.message.clear();
  worker_ = std::jthread([shared = shared_, job = std::move(job)](std::stop_token stop) {
    Done done;
    done.base = job.base;
    done.rigger = job.rigger;
    auto progress = [&](double fraction) {
      shared->progress = fraction;
      return !stop.stop_requested();
    };
    if (!done.rigger) {
      const auto start = std::chrono::steady_clock::now();
      ModelRigger::Created created = ModelRigger::create(*job.base, progress);
      done.prepare_seconds = seconds_since(start);
      if (!created.rigger) {
        done.error = created.error;
        done.cancelled = created.cancelled || stop.stop_requested();
        const std::lock_guard lock(shared->mutex);
        shared->done = std::move(done);
        return;
      }
      done.rigger = std::move(created.rigger);
      done.built_rigger = true;
    }
    shared->progress = 0.0;
    shared->phase = static_cast<int>(RigPhase::Rigging);
    auto model = std::make_shared<scene::Model>(*job.base);
    rigging::RigResult result = done.rigger->rig(*model, job.handles, progress);
    done.report = result.rig.report;
    done.error = result.error;
    done.cancelled = result.cancelled;
    if (result.ok()) done.model = std::move(model);
    const std::lock_guard lock(shared->mutex);
    shared->done = std::move(done);
  });
}

bool EditingSession::poll() {
  // Workers of an earlier model finish in the background; join them once they are done.
  for (std::size_t i = 0; i < retired_.size();) {
    bool finished = false;
    {
      const std::lock_guard lock(retired_shared_[i]->mutex);
      finished = retired_shared_[i]->done.has_value();
    }
    if (finished) {
      retired_[i].join();
      retired_.erase(retired_.begin() + static_cast<std::ptrdiff_t>(i));
      retired_shared_.erase(retired_shared_.begin() + static_cast<std::ptrdiff_t>(i));
    } else {
      ++i;
    }
  }

  const std::uint64_t version = model_version_;
  if (worker_.joinable()) {
    std::optional<Done> done;
    {
      const std::lock_guard lock(shared_->mutex);
      done = std::move(shared_->done);
      shared_->done.reset();
    }
    if (done) {
      worker_.join();
      install(std::move(*done));
    }
  }
  if (!worker_.joinable() && pending_handles_ > 0 && base_) {
    const int handles = pending_handles_;
    pending_handles_ = 0;
    start_job(handles);
  }
  return version != model_version_;
}

void EditingSession::install(Done done) {
  if (done.base != base_) return;  // work for a model that has been replaced
  if (done.rigger) rigger_ = done.rigger;
  if (done.built_rigger) status_.prepare_seconds = done.prepare_seconds;
  if (!done.model) {
    status_.phase = done.cancelled ? RigPhase::Cancelled : RigPhase::Failed;
    status_.message = done.cancelled ? "rigging cancelled" : done.error;
    return;
  }

  // The pose to put on the new rig: a restored one, or the current one carried across.
  scene::Pose pose = scene::rest_pose(done.model->skeleton);
  if (restored_pose_) {
    if (restored_pose_->local.size() == pose.local.size()) pose = *restored_pose_;
    restored_pose_.reset();
  } else if (rigged() && model_base_ == base_ && poser_.pose() != scene::rest_pose(model_->skeleton)) {
    pose = fit_pose(*done.model, posed_positions(*model_, poser_.pose()));
  }
  const posing::DragMode mode = poser_.mode();
  if (std::string error = poser_.set_rig(done.model->skeleton, pose); !error.empty()) {
    status_.phase = RigPhase::Failed;
    status_.message = "the new rig was refused: " + error;
    return;
  }
  poser_.set_mode(mode);
  model_ = std::move(done.model);
  model_base_ = base_;
  ++model_version_;
  status_.phase = RigPhase::Ready;
  status_.handles = done.report.handles;
  status_.rig_seconds = done.report.rig_seconds;
  status_.skin_seconds = done.report.skin_seconds + done.report.post_seconds;
  status_.message.clear();
  for (const std::string& note : done.report.notes) {
    status_.message += (status_.message.empty() ? "" : "; ") + note;
  }
  saved_pose_version_ = poser_.pose_version();
  autosave();
}

bool EditingSession::wait_for_rig(double timeout_seconds) {
  const auto start = std::chrono::steady_clock::now();
  while (true) {
    poll();
    if (!rig_busy()) return true;
    if (seconds_since(start) > timeout_seconds) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

RigStatus EditingSession::rig_status() const {
  RigStatus s = status_;
  if (worker_.joinable() && shared_) {
    s.phase = static_cast<RigPhase>(shared_->phase.load());
    s.progress = shared_->progress.load();
  }
  return s;
}

void EditingSession::set_handle_count(int handles) {
  if (!base_) return;
  handles = std::max(1, handles);
  if (!worker_.joinable() && rigged() && model_base_ == base_ && handles == handles_) return;
  handles_ = handles;
  status_.requested_handles = handles;
  pending_handles_ = handles;
  // A rig at the old count is abandoned; building the rigger is kept, since every count needs it.
  if (worker_.joinable() && shared_->phase.load() == static_cast<int>(RigPhase::Rigging)) {
    worker_.request_stop();
  }
  poll();
}

void EditingSession::cancel_rig() {
  pending_handles_ = 0;
  if (worker_.joinable()) worker_.request_stop();
}

void EditingSession::set_placement(const Placement& placement) {
  placement_ = placement;
  autosave();
}

glm::mat4 EditingSession::model_to_world() const {
  return placement_matrix(placement_, base_point_);
}

bool EditingSession::place_at(const ar::CameraFrame& frame, const camera::DisplayTransform& display,
                              const glm::vec2& view_pixel) {
  const std::optional<ar::HitResult> hit = ar::hit_test(frame, display, view_pixel);
  if (!hit) return false;
  placement_.position = hit->position;
  autosave();
  return true;
}

void EditingSession::touch(const posing::TouchEvent& event, const posing::GestureView& view) {
  if (!rigged()) return;
  poser_.touch(event, view);
  autosave_if_changed();
}

void EditingSession::frame(const posing::GestureView& view) {
  if (rigged()) poser_.frame(view);
}

bool EditingSession::undo() {
  const bool done = rigged() && poser_.undo();
  autosave_if_changed();
  return done;
}

bool EditingSession::redo() {
  const bool done = rigged() && poser_.redo();
  autosave_if_changed();
  return done;
}

void EditingSession::reset_pose() {
  if (!rigged()) return;
  poser_.reset_pose();
  autosave_if_changed();
}

void EditingSession::set_mode(posing::DragMode mode) {
  poser_.set_mode(mode);
  autosave();
}

std::string EditingSession::commit() {
  if (!rigged()) return "nothing to commit: the model is not rigged yet";
  if (worker_.joinable()) return "rigging is in progress; commit once it is done";
  auto baked = std::make_shared<const scene::Model>(bake_pose(*model_, poser_.pose()));
  base_ = baked;
  model_ = baked;
  rigger_.reset();
  committed_ = true;
  committed_written_to_.clear();
  restored_pose_.reset();
  base_point_ = base_centre(*base_);
  ++model_version_;
  (void)poser_.set_rig({}, {});
  start_job(handles_);
  autosave();
  return {};
}

std::string EditingSession::export_glb(const std::string& path, ExportKind kind) const {
  if (!model_) return path + ": no model to export";
  if (!rigged()) return scene::save_glb(*model_, path);
  if (kind == ExportKind::Baked) return scene::save_glb(bake_pose(*model_, poser_.pose()), path);
  scene::ExportOptions options;
  const scene::Pose pose = poser_.pose();
  options.pose = &pose;
  return scene::save_glb(*model_, path, options);
}

SessionState EditingSession::state() const {
  SessionState s;
  s.model_path = model_path_;
  if (committed_) s.committed_model = committed_file;
  s.handles = handles_;
  s.rotate_mode = poser_.mode() == posing::DragMode::Rotate;
  s.placement = placement_;
  if (restored_pose_) {
    s.pose = *restored_pose_;
  } else if (rigged()) {
    s.pose = poser_.pose();
  }
  s.view = view_;
  return s;
}

std::string EditingSession::save(const std::string& path) {
  if (!base_) return path + ": no model to save a session for";
  if (committed_) {
    const std::string committed =
        (std::filesystem::path(path).parent_path() / committed_file).string();
    if (committed_written_to_ != committed) {
      if (std::string error = scene::save_glb(*base_, committed); !error.empty()) return error;
      committed_written_to_ = committed;
    }
  }
  return save_session_file(state(), path);
}

std::string EditingSession::restore(const std::string& path) {
  SessionState s;
  if (std::string error = load_session_file(path, s); !error.empty()) return error;
  std::string model = s.model_path;
  if (!s.committed_model.empty()) {
    model = (std::filesystem::path(path).parent_path() / s.committed_model).string();
  }
  if (std::string error = load_model(model, s.handles); !error.empty()) {
    return path + ": cannot open its model: " + error;
  }
  model_path_ = s.model_path;
  if (!s.committed_model.empty()) {
    committed_ = true;
    committed_written_to_ = model;
  }
  placement_ = s.placement;
  poser_.set_mode(s.rotate_mode ? posing::DragMode::Rotate : posing::DragMode::Translate);
  if (!s.pose.local.empty()) restored_pose_ = s.pose;
  view_ = s.view;
  return {};
}

void EditingSession::autosave() {
  if (autosave_path_.empty() || !base_) return;
  autosave_error_ = save(autosave_path_);
  if (autosave_error_.empty()) {
    ++autosave_count_;
    saved_pose_version_ = poser_.pose_version();
  }
}

void EditingSession::autosave_if_changed() {
  if (poser_.gesture_active() || poser_.pose_version() == saved_pose_version_) return;
  autosave();
}

}  // namespace posable::editor
