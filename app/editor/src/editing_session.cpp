#include <editor/editing_session.h>

#include <algorithm>
#include <chrono>
#include <exception>
#include <filesystem>
#include <new>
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

constexpr int save_key = 1;  // IoWorker coalescing key of session saves

// Runs `body`, turning anything it throws into a message: nothing thrown on a worker may escape it.
template <typename Body>
std::string guarded(Body&& body) {
  try {
    body();
    return {};
  } catch (const std::bad_alloc&) {
    return "out of memory";
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "unknown error";
  }
}

}  // namespace

struct EditingSession::Job {
  std::shared_ptr<const scene::Model> base;
  std::uint64_t shape = 0;                    // base_shape_ when started
  std::shared_ptr<const ModelRigger> rigger;  // null: build it first
  int handles = 0;
};

struct EditingSession::Done {
  std::shared_ptr<const scene::Model> base;
  std::uint64_t shape = 0;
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
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::optional<Done> done;  // set once by the worker, taken by poll()
};

// A model read from a file (or a saved session and its model), ready to replace the current one.
struct EditingSession::Loaded {
  std::string path;  // what the person opened
  int handles = 0;
  scene::LoadResult model;
  std::optional<SessionState> saved;  // set when a saved session was opened
  std::string saved_path;             // its file
  std::string model_file;             // the file the model was read from
  std::string error;
};

namespace {

// Reads what open_model()/open_saved() and their blocking twins need; never throws. The images
// are kept encoded: rigging needs none of them, and the ones the renderer draws are decoded on the
// I/O thread while the model rigs (EditingSession::decode_images).
void read_model(const std::string& file, scene::LoadResult& out, std::string& error) {
  error = guarded([&] { out = scene::load_model(file, {}, scene::Images::encoded); });
  if (!error.empty()) {
    error = file + ": " + error;
  } else if (!out.ok()) {
    error = out.error;
  } else if (out.model.vertex_count() == 0 || out.model.triangle_count() == 0) {
    error = file + ": the model has no triangles";
  }
}

std::string committed_path_for(const std::string& session_path) {
  return (std::filesystem::path(session_path).parent_path() / committed_file).string();
}

void read_saved(const std::string& path, SessionState& state, std::string& model_file,
                scene::LoadResult& model, std::string& error) {
  if (error = load_session_file(path, state); !error.empty()) return;
  model_file = state.model_path;
  if (!state.committed_model.empty()) {
    model_file = (std::filesystem::path(path).parent_path() / state.committed_model).string();
  }
  read_model(model_file, model, error);
  if (!error.empty()) error = path + ": cannot open its model: " + error;
}

}  // namespace

EditingSession::EditingSession() = default;

EditingSession::~EditingSession() {
  if (shared_) shared_->stop = true;
  for (const std::shared_ptr<Shared>& shared : retired_shared_) shared->stop = true;
  if (worker_.joinable()) worker_.join();
  for (std::thread& t : retired_) t.join();
  // io_ goes next (it is the last member) and finishes the saves still queued.
}

void EditingSession::retire_worker() {
  if (!worker_.joinable()) return;
  shared_->stop = true;
  retired_.push_back(std::move(worker_));
  retired_shared_.push_back(std::move(shared_));
  worker_ = std::thread();
}

std::string EditingSession::load_model(const std::string& path, int handles) {
  Loaded loaded;
  loaded.path = path;
  loaded.handles = handles;
  loaded.model_file = path;
  read_model(path, loaded.model, loaded.error);
  if (!loaded.error.empty()) return loaded.error;
  loading_ = 0;  // a blocking load supersedes one in flight
  return install_model(std::move(loaded));
}

void EditingSession::open_model(const std::string& path, int handles) {
  const std::uint64_t serial = ++load_serial_;
  loading_ = serial;
  status_.phase = RigPhase::Loading;
  status_.message.clear();
  io_.post([this, path, handles, serial]() -> IoWorker::Completion {
    auto loaded = std::make_shared<Loaded>();
    loaded->path = path;
    loaded->handles = handles;
    loaded->model_file = path;
    read_model(path, loaded->model, loaded->error);
    return [this, loaded, serial] {
      if (loading_ != serial) return;  // superseded
      loading_ = 0;
      if (std::string error =
              loaded->error.empty() ? install_model(std::move(*loaded)) : loaded->error;
          !error.empty()) {
        status_.phase = rigged() ? RigPhase::Ready : RigPhase::Failed;
        status_.message = error;
      }
    };
  });
}

// Installs a model read from a file: the current one, its rig and pose are replaced. Returns ""
// or why the model cannot be used (nothing changed then).
std::string EditingSession::install_model(Loaded loaded) {
  scene::Model& model = loaded.model.model;
  model.skeleton.joints.clear();
  for (scene::Mesh& mesh : model.meshes) {
    mesh.joints.clear();
    mesh.weights.clear();
    mesh.joints_1.clear();
    mesh.weights_1.clear();
  }
  retire_worker();
  pending_handles_ = 0;
  base_ = std::make_shared<const scene::Model>(std::move(model));
  ++base_shape_;
  model_ = base_;
  rigger_.reset();
  model_path_ = loaded.path;
  committed_ = false;
  committed_written_to_.clear();
  committed_written_.reset();
  restored_pose_.reset();
  ++model_version_;
  (void)poser_.set_rig({}, {});
  base_point_ = base_centre(*base_);
  placement_ = Placement{};
  placement_.scale = fit_scale(*base_, default_size_metres);
  handles_ = std::max(1, loaded.handles);
  ++opened_;
  placed_ = false;
  placement_restored_ = loaded.saved && loaded.saved->placement;
  if (loaded.saved) {
    const SessionState& s = *loaded.saved;
    handles_ = std::max(1, s.handles);
    model_path_ = s.model_path;
    if (!s.committed_model.empty()) {
      committed_ = true;
      committed_written_to_ = loaded.model_file;
      committed_written_ = base_;
    }
    if (s.placement) {
      placement_ = *s.placement;
      placed_ = true;
    }
    poser_.set_mode(s.rotate_mode ? posing::DragMode::Rotate : posing::DragMode::Translate);
    if (!s.pose.local.empty()) restored_pose_ = s.pose;
    view_ = s.view;
  }
  status_ = RigStatus{};
  status_.requested_handles = handles_;
  start_job(handles_);
  decode_images();
  return {};
}

void EditingSession::decode_images() {
  // Only what decoding reads goes to the I/O thread: the images (their bytes are shared) and
  // the textures and materials that say which of them are drawn.
  auto pictures = std::make_shared<scene::Model>();
  pictures->images = base_->images;
  pictures->textures = base_->textures;
  pictures->materials = base_->materials;
  if (!scene::has_base_color_to_decode(*pictures)) return;  // an untextured model: nothing to do
  const std::uint64_t opened = opened_;
  decoding_ = opened;
  io_.post([this, pictures, opened]() -> IoWorker::Completion {
    // An image that does not decode after all is drawn without its texture, as the import
    // leaves out one whose header it cannot read.
    const std::string thrown = guarded([&] { (void)scene::decode_base_color_images(*pictures); });
    return [this, pictures, opened, thrown] {
      if (opened_ != opened) return;  // another model was opened meanwhile
      decoding_ = 0;
      if (!thrown.empty()) {
        status_.message = "decoding the model's textures failed: " + thrown;
        return;
      }
      // The pixels go into the model as drawn and the one being rigged; a rig still on the
      // worker takes them when it is installed (install()).
      const auto with_pixels = [&](const std::shared_ptr<const scene::Model>& m) {
        if (!m || m->images.size() != pictures->images.size()) return m;
        auto copy = std::make_shared<scene::Model>(*m);
        copy->images = pictures->images;
        return std::shared_ptr<const scene::Model>(std::move(copy));
      };
      const std::shared_ptr<const scene::Model> old_base = base_;
      base_ = with_pixels(base_);
      model_ = model_ == old_base ? base_ : with_pixels(model_);
      if (model_base_ == old_base) model_base_ = base_;
      if (committed_written_ == old_base) committed_written_ = base_;
      ++model_version_;
    };
  });
}

void EditingSession::start_job(int handles) {
  Job job{base_, base_shape_, rigger_, handles};
  shared_ = std::make_shared<Shared>();
  shared_->phase = static_cast<int>(rigger_ ? RigPhase::Rigging : RigPhase::Preparing);
  status_.phase = rigger_ ? RigPhase::Rigging : RigPhase::Preparing;
  status_.requested_handles = handles;
  status_.message.clear();
  worker_ = std::thread([shared = shared_, job = std::move(job)] {
    Done done;
    done.base = job.base;
    done.shape = job.shape;
    done.rigger = job.rigger;
    auto progress = [&](double fraction) {
      shared->progress = fraction;
      return !shared->stop.load();
    };
    const std::string thrown = guarded([&] {
      if (!done.rigger) {
        const auto start = std::chrono::steady_clock::now();
        ModelRigger::Created created = ModelRigger::create(*job.base, progress);
        done.prepare_seconds = seconds_since(start);
        if (!created.rigger) {
          done.error = created.error;
          done.cancelled = created.cancelled || shared->stop.load();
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
    });
    if (!thrown.empty()) {
      done.model.reset();
      done.cancelled = false;
      done.error = "rigging failed: " + thrown;
    }
    const std::lock_guard lock(shared->mutex);
    shared->done = std::move(done);
  });
}

bool EditingSession::poll() {
  io_.poll();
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
  if (done.shape != base_shape_) return;  // work for a model that has been replaced
  if (done.base != base_ && done.model) {
    // The textures were decoded while it rigged: the rig takes them.
    auto model = std::make_shared<scene::Model>(*done.model);
    model->images = base_->images;
    done.model = std::move(model);
  }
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
  } else if (rigged() && model_base_ == base_ &&
             poser_.pose() != scene::rest_pose(model_->skeleton)) {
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
  status_.report = done.report;
  if (rigger_) status_.welded_vertices = rigger_->rigger().preparation().welded_vertices;
  status_.message.clear();  // rigging's notes stay in the report
  saved_pose_version_ = poser_.pose_version();
  autosave();
}

bool EditingSession::wait_for_rig(double timeout_seconds) {
  const auto start = std::chrono::steady_clock::now();
  while (true) {
    poll();
    if (!rig_busy() && decoding_ == 0) return true;
    if (seconds_since(start) > timeout_seconds) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

RigStatus EditingSession::rig_status() const {
  RigStatus s = status_;
  if (loading_ != 0) {
    s.phase = RigPhase::Loading;
  } else if (worker_.joinable() && shared_) {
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
    shared_->stop = true;
  }
  poll();
}

void EditingSession::cancel_rig() {
  pending_handles_ = 0;
  if (worker_.joinable()) shared_->stop = true;
}

void EditingSession::set_placement(const Placement& placement) {
  placement_ = placement;
  placed_ = true;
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
  placed_ = true;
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
  ++base_shape_;
  model_ = baked;
  rigger_.reset();
  committed_ = true;
  committed_written_to_.clear();
  committed_written_.reset();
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
  if (!rigged()) return scene::save_glb(*model_, path).message();
  if (kind == ExportKind::Baked) {
    return scene::save_glb(bake_pose(*model_, poser_.pose()), path).message();
  }
  scene::ExportOptions options;
  const scene::Pose pose = poser_.pose();
  options.pose = &pose;
  return scene::save_glb(*model_, path, options).message();
}

std::string EditingSession::export_glb_async(const std::string& path, ExportKind kind,
                                             std::function<void(const std::string&)> done) {
  if (!model_) return path + ": no model to export";
  std::shared_ptr<const scene::Model> model = model_;
  std::optional<scene::Pose> pose;
  if (rigged()) pose = poser_.pose();
  io_.post([path, kind, model, pose, done = std::move(done)]() -> IoWorker::Completion {
    std::string error;
    if (const std::string thrown = guarded([&] {
          if (!pose) {
            error = scene::save_glb(*model, path).message();
          } else if (kind == ExportKind::Baked) {
            error = scene::save_glb(bake_pose(*model, *pose), path).message();
          } else {
            scene::ExportOptions options;
            options.pose = &*pose;
            error = scene::save_glb(*model, path, options).message();
          }
        });
        !thrown.empty()) {
      error = path + ": " + thrown;
    }
    return [done, error] {
      if (done) done(error);
    };
  });
  return {};
}

SessionState EditingSession::state() const {
  SessionState s;
  s.model_path = model_path_;
  if (committed_) s.committed_model = committed_file;
  s.handles = handles_;
  s.rotate_mode = poser_.mode() == posing::DragMode::Rotate;
  if (placed_) s.placement = placement_;
  if (restored_pose_) {
    s.pose = *restored_pose_;
  } else if (rigged()) {
    s.pose = poser_.pose();
  }
  s.view = view_;
  return s;
}

// Queues a save of the current state to `path` (replacing a save still waiting its turn) and the
// committed model beside it when that file does not hold it yet; `done` gets "" or the message.
void EditingSession::post_save(const std::string& path,
                               std::function<void(const std::string&)> done) {
  const SessionState snapshot = state();
  std::shared_ptr<const scene::Model> committed;
  std::string committed_path;
  if (committed_) {
    committed_path = committed_path_for(path);
    if (committed_written_to_ != committed_path || committed_written_ != base_) committed = base_;
  }
  io_.post_coalesced(save_key,
                     [this, path, snapshot, committed, committed_path,
                      done = std::move(done)]() -> IoWorker::Completion {
                       std::string error;
                       if (const std::string thrown = guarded([&] {
                             if (committed)
                               error = scene::save_glb(*committed, committed_path).message();
                             if (error.empty()) error = save_session_file(snapshot, path);
                           });
                           !thrown.empty()) {
                         error = path + ": " + thrown;
                       }
                       return [this, error, committed, committed_path, done] {
                         if (error.empty()) {
                           if (committed) {
                             committed_written_to_ = committed_path;
                             committed_written_ = committed;
                           }
                           ++autosave_count_;
                         }
                         if (done) done(error);
                       };
                     });
}

std::string EditingSession::save(const std::string& path) {
  if (!base_) return path + ": no model to save a session for";
  std::string result;
  post_save(path, [&result](const std::string& error) { result = error; });
  io_.wait_idle();
  return result;
}

std::string EditingSession::restore(const std::string& path) {
  Loaded loaded;
  loaded.path = path;
  SessionState state;
  read_saved(path, state, loaded.model_file, loaded.model, loaded.error);
  if (!loaded.error.empty()) return loaded.error;
  loaded.saved = std::move(state);
  loading_ = 0;
  return install_model(std::move(loaded));
}

void EditingSession::open_saved(const std::string& path) {
  const std::uint64_t serial = ++load_serial_;
  loading_ = serial;
  status_.phase = RigPhase::Loading;
  status_.message.clear();
  io_.post([this, path, serial]() -> IoWorker::Completion {
    auto loaded = std::make_shared<Loaded>();
    loaded->path = path;
    SessionState state;
    read_saved(path, state, loaded->model_file, loaded->model, loaded->error);
    if (loaded->error.empty()) loaded->saved = std::move(state);
    return [this, loaded, serial] {
      if (loading_ != serial) return;
      loading_ = 0;
      if (std::string error =
              loaded->error.empty() ? install_model(std::move(*loaded)) : loaded->error;
          !error.empty()) {
        status_.phase = rigged() ? RigPhase::Ready : RigPhase::Failed;
        status_.message = error;
      }
    };
  });
}

void EditingSession::hold_autosave(bool hold) {
  autosave_held_ = hold;
  if (!hold && autosave_wanted_) autosave();
}

void EditingSession::autosave() {
  if (autosave_path_.empty() || !base_) return;
  if (autosave_held_) {
    autosave_wanted_ = true;
    return;
  }
  autosave_wanted_ = false;
  saved_pose_version_ = poser_.pose_version();
  post_save(autosave_path_, [this](const std::string& error) { autosave_error_ = error; });
}

void EditingSession::autosave_if_changed() {
  if (poser_.gesture_active() || poser_.pose_version() == saved_pose_version_) return;
  autosave();
}

}  // namespace posable::editor
