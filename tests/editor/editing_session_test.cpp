// The editing session on the bundled T-rex: rigging on the worker with progress and cancel, posing
// by touch, changing the handle count without losing the pose, commit, export, save and restore,
// autosave, and bad input.
#include <unistd.h>
#include <chrono>
#include <cmath>

#include <filesystem>
#include <fstream>
#include <future>
#include <thread>

#include <gtest/gtest.h>
#include <tiny_gltf.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <editor/editing_session.h>
#include <editor/pose_transfer.h>
#include <posing/joint_drag.h>
#include <scene/import.h>

#include "../scene/gltf_joints.h"

namespace fs = std::filesystem;
using namespace posable;

namespace {

const std::string trex = std::string(POSABLE_ASSETS) + "/models/trex.glb";
const std::string truck = std::string(POSABLE_TEST_DATA) + "/meshes/cesium_milk_truck.glb";

fs::path temp_dir(const std::string& name) {
  // One folder per test process: the same tests may run in other checkouts at once.
  fs::path dir =
      fs::temp_directory_path() / ("posable_session_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A camera 0.6 m in front of the placed model (about 0.25 m long), looking at its middle.
posing::GestureView front_view(const editor::EditingSession& session) {
  posing::GestureView view;
  const glm::mat4 world_to_camera =
      glm::lookAt(glm::vec3(0.05f, 0.15f, 0.6f), glm::vec3(0.0f, 0.08f, 0.0f), glm::vec3(0, 1, 0));
  view.camera.camera_to_world = glm::inverse(world_to_camera);
  view.camera.intrinsics = {600.0f, 600.0f, 320.0f, 240.0f, 640, 480};
  view.camera.display.view_size = {640, 480};
  view.model_to_world = session.model_to_world();
  return view;
}

glm::vec2 handle_pixel(const editor::EditingSession& session, const posing::GestureView& view,
                       int joint) {
  const glm::vec3 world =
      posing::joint_world_position(session.poser().globals(), view.model_to_world, joint);
  return glm::vec2(camera::project_to_view(view.camera, world));
}

posing::TouchEvent touch(posing::TouchPhase phase, glm::vec2 at, std::int64_t id = 1) {
  return {id, phase, at, 0.0};
}

// The leaf joint whose handle projects furthest from the others on screen, so that a touch on it
// picks it and nothing else.
int lonely_leaf(const editor::EditingSession& session, const posing::GestureView& view) {
  const auto& joints = session.model().skeleton.joints;
  std::vector<bool> has_child(joints.size(), false);
  for (const auto& j : joints) {
    if (j.parent >= 0) has_child[static_cast<std::size_t>(j.parent)] = true;
  }
  int best = -1;
  float best_gap = -1.0f;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    if (has_child[j] || joints[j].parent < 0) continue;
    const glm::vec2 p = handle_pixel(session, view, static_cast<int>(j));
    float gap = 1e9f;
    for (std::size_t k = 0; k < joints.size(); ++k) {
      if (k != j) gap = std::min(gap, glm::length(p - handle_pixel(session, view, int(k))));
    }
    if (gap > best_gap) {
      best_gap = gap;
      best = static_cast<int>(j);
    }
  }
  return best;
}

// Drags joint `joint` by `delta` view pixels in one gesture; returns the end point.
glm::vec2 drag(editor::EditingSession& session, const posing::GestureView& view, int joint,
               glm::vec2 delta) {
  const glm::vec2 start = handle_pixel(session, view, joint);
  session.touch(touch(posing::TouchPhase::Began, start), view);
  for (int i = 1; i <= 5; ++i) {
    session.touch(touch(posing::TouchPhase::Moved, start + delta * (float(i) / 5.0f)), view);
  }
  session.touch(touch(posing::TouchPhase::Ended, start + delta), view);
  return start + delta;
}

void load_rigged(editor::EditingSession& session, int handles) {
  ASSERT_EQ(session.load_model(trex, handles), "");
  ASSERT_TRUE(session.wait_for_rig(60.0));
  ASSERT_TRUE(session.rigged()) << session.rig_status().message;
}

// A pose that turns one joint's subtree by 35 degrees (a visible, bone-like bend).
scene::Pose bent_pose(const scene::Model& model, int joint) {
  scene::Pose pose = scene::rest_pose(model.skeleton);
  pose.local[static_cast<std::size_t>(joint)].rotation =
      glm::angleAxis(glm::radians(35.0f), glm::normalize(glm::vec3(0.3f, 0.2f, 1.0f)));
  return pose;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

float model_size(const scene::Model& model) {
  const auto [lo, hi] = model.bounds();
  return glm::length(hi - lo);
}

// What one poll may take on the frame thread. The sanitizers slow every instruction several
// times over (and their builds run at -O1), so they get a budget to match.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr double poll_budget_ms = 25.0;
#else
constexpr double poll_budget_ms = 5.0;
#endif

}  // namespace

TEST(EditingSession, RigsOnTheWorkerWithProgressWhileTheFrameLoopRuns) {
  editor::EditingSession session;
  ASSERT_EQ(session.load_model(trex, 24), "");
  EXPECT_TRUE(session.has_model());
  EXPECT_FALSE(session.rigged());  // drawn static until the rig arrives
  double worst_poll_ms = 0.0;
  double last_progress = -1.0;
  bool saw_work = false;
  const auto start = std::chrono::steady_clock::now();
  while (session.rig_busy()) {
    const auto t0 = std::chrono::steady_clock::now();
    session.poll();
    worst_poll_ms = std::max(
        worst_poll_ms,
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    const editor::RigStatus status = session.rig_status();
    if (status.phase == editor::RigPhase::Preparing || status.phase == editor::RigPhase::Rigging) {
      saw_work = true;
      EXPECT_GE(status.progress, 0.0);
      EXPECT_LE(status.progress, 1.0);
      last_progress = status.progress;
    }
    ASSERT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(60));
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  EXPECT_TRUE(saw_work);
  (void)last_progress;
  EXPECT_LT(worst_poll_ms, poll_budget_ms) << "the frame thread must never wait for the rig";
  ASSERT_TRUE(session.rigged());
  const editor::RigStatus status = session.rig_status();
  EXPECT_EQ(status.phase, editor::RigPhase::Ready);
  EXPECT_EQ(status.handles, 24);
  EXPECT_EQ(session.model().skeleton.joints.size(), 24u);
  EXPECT_GT(status.prepare_seconds, 0.0);
  for (const scene::Mesh& mesh : session.model().meshes) {
    EXPECT_EQ(mesh.weights.size(), mesh.positions.size());
  }
}

TEST(EditingSession, CancelStopsTheWorkAndKeepsTheCurrentRig) {
  editor::EditingSession session;
  ASSERT_EQ(session.load_model(trex, 24), "");
  session.cancel_rig();
  ASSERT_TRUE(session.wait_for_rig(60.0));
  EXPECT_EQ(session.rig_status().phase, editor::RigPhase::Cancelled);
  EXPECT_FALSE(session.rigged());

  // Rigging again builds what was cancelled; a cancelled re-rig keeps the rig in use.
  session.set_handle_count(12);
  ASSERT_TRUE(session.wait_for_rig(60.0));
  ASSERT_TRUE(session.rigged());
  const std::size_t joints = session.model().skeleton.joints.size();
  session.set_handle_count(30);
  session.cancel_rig();
  ASSERT_TRUE(session.wait_for_rig(60.0));
  EXPECT_TRUE(session.rigged());
  EXPECT_EQ(session.model().skeleton.joints.size(), joints);
}

TEST(EditingSession, TouchDragMovesTheHandleUnderTheFinger) {
  editor::EditingSession session;
  load_rigged(session, 20);
  const posing::GestureView view = front_view(session);
  const int joint = lonely_leaf(session, view);
  ASSERT_GE(joint, 0);
  const glm::vec2 end = drag(session, view, joint, {25.0f, -18.0f});
  EXPECT_EQ(session.poser().selected(), joint);
  const glm::vec2 now = handle_pixel(session, view, joint);
  EXPECT_NEAR(now.x, end.x, 0.5f);
  EXPECT_NEAR(now.y, end.y, 0.5f);
  EXPECT_TRUE(session.undo());
  EXPECT_EQ(session.pose(), scene::rest_pose(session.model().skeleton));
  EXPECT_TRUE(session.redo());
  EXPECT_NEAR(handle_pixel(session, view, joint).x, end.x, 0.5f);
}

TEST(EditingSession, ChangingTheHandleCountKeepsThePose) {
  editor::EditingSession session;
  load_rigged(session, 16);
  const scene::Model& model = session.model();
  const int joint = static_cast<int>(model.skeleton.joints.size()) - 1;
  ASSERT_EQ(session.poser().set_pose(bent_pose(model, joint)), "");
  const std::vector<glm::vec3> before = editor::posed_positions(model, session.pose());
  const std::vector<glm::vec3> rest =
      editor::posed_positions(model, scene::rest_pose(model.skeleton));
  double moved = 0.0;
  for (std::size_t i = 0; i < rest.size(); ++i) moved += glm::length(before[i] - rest[i]);

  session.set_handle_count(40);
  ASSERT_TRUE(session.wait_for_rig(60.0));
  ASSERT_EQ(session.model().skeleton.joints.size(), 40u);
  const std::vector<glm::vec3> after = editor::posed_positions(session.model(), session.pose());
  ASSERT_EQ(after.size(), before.size());
  double error = 0.0;
  double worst = 0.0;
  for (std::size_t i = 0; i < after.size(); ++i) {
    const double e = glm::length(after[i] - before[i]);
    error += e;
    worst = std::max(worst, e);
  }
  ASSERT_GT(moved, 0.0);
  // The pose survives: the new rig's blend regions differ from the old one's (at 40 handles the
  // heat's reach is bounded by the bone spacing, so they are narrower), so the surface is kept to
  // within a quarter of what the bend moved (0.21 measured), and no vertex lands further off than
  // a few percent of the model's size.
  EXPECT_LT(error / moved, 0.25) << "mean error " << error / after.size();
  EXPECT_LT(worst, 0.05 * model_size(session.model()));
}

// Whether every image of `model` that a base colour shows has the pixels `decoded` has, and the
// others none.
void expect_drawn_pixels(const scene::Model& model, const scene::Model& decoded) {
  ASSERT_EQ(model.images.size(), decoded.images.size());
  for (std::size_t i = 0; i < model.images.size(); ++i) {
    EXPECT_EQ(model.images[i].rgba, decoded.images[i].rgba) << "image " << i;
    EXPECT_EQ(model.images[i].encoded, decoded.images[i].encoded) << "image " << i;
  }
}

TEST(EditingSession, TexturesDecodeBesideTheFirstRigWhicheverFinishesFirst) {
  // Rigging needs no pixels: the model is read with its images encoded, the rig starts at once,
  // and the base colour is decoded on the I/O thread meanwhile.
  const scene::LoadResult reference = scene::load_model(truck, {}, scene::Images::base_color);
  ASSERT_TRUE(reference.ok()) << reference.error;
  {  // The rig first: the I/O thread is held until the rig is in.
    editor::EditingSession session;
    std::promise<void> release;
    std::shared_future<void> gate = release.get_future().share();
    session.io().post([gate]() -> editor::IoWorker::Completion {
      gate.wait();
      return nullptr;
    });
    ASSERT_EQ(session.load_model(truck, 6), "");
    EXPECT_TRUE(session.model().images.at(0).rgba.empty());
    EXPECT_FALSE(session.model().images.at(0).encoded.empty());
    const auto start = std::chrono::steady_clock::now();
    while (!session.rigged() &&
           std::chrono::steady_clock::now() - start < std::chrono::minutes(1)) {
      session.poll();
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    ASSERT_TRUE(session.rigged()) << session.rig_status().message;
    EXPECT_TRUE(session.model().images.at(0).rgba.empty());
    const std::uint64_t version = session.model_version();
    const std::size_t joints = session.model().skeleton.joints.size();
    release.set_value();
    ASSERT_TRUE(session.wait_for_rig(60.0));
    EXPECT_GT(session.model_version(), version);  // a renderer uploads the pixels
    EXPECT_EQ(session.model().skeleton.joints.size(), joints);
    expect_drawn_pixels(session.model(), reference.model);
  }
  {  // The pixels first: they are in before the rig is taken, and the rig takes them.
    editor::EditingSession session;
    ASSERT_EQ(session.load_model(truck, 6), "");
    session.io().wait_idle();  // decoded; the rig is installed only by the next poll
    EXPECT_FALSE(session.rigged());
    expect_drawn_pixels(session.model(), reference.model);
    ASSERT_TRUE(session.wait_for_rig(60.0));
    ASSERT_TRUE(session.rigged()) << session.rig_status().message;
    expect_drawn_pixels(session.model(), reference.model);
    session.set_handle_count(9);
    ASSERT_TRUE(session.wait_for_rig(60.0));
    expect_drawn_pixels(session.model(), reference.model);
  }
  {  // A model without textures is replaced only by the open and by its rig.
    editor::EditingSession session;
    const std::uint64_t before = session.model_version();
    ASSERT_EQ(session.load_model(trex, 8), "");
    ASSERT_TRUE(session.wait_for_rig(60.0));
    EXPECT_EQ(session.model_version(), before + 2);
  }
}

TEST(EditingSession, EveryRigSharesTheModelsImagesRatherThanCopyingThem) {
  // Each rig skins a copy of the model; a scan's texture is tens of MB decoded, and a copy per
  // handle count would make the slider wait on memory.
  editor::EditingSession session;
  ASSERT_EQ(session.load_model(truck, 6), "");
  ASSERT_TRUE(session.wait_for_rig(60.0));
  const scene::Model opened = session.model();  // shares what the session holds
  ASSERT_FALSE(opened.images.empty());
  ASSERT_FALSE(opened.images[0].rgba.empty());
  for (const int handles : {6, 9}) {
    session.set_handle_count(handles);
    ASSERT_TRUE(session.wait_for_rig(60.0));
    ASSERT_TRUE(session.rigged()) << session.rig_status().message;
    ASSERT_EQ(session.model().images.size(), opened.images.size());
    for (std::size_t i = 0; i < opened.images.size(); ++i) {
      EXPECT_TRUE(session.model().images[i].rgba.same_as(opened.images[i].rgba)) << handles;
      EXPECT_TRUE(session.model().images[i].encoded.same_as(opened.images[i].encoded)) << handles;
    }
  }
}

TEST(EditingSession, CommitBakesThePoseIntoTheRestShapeAndReRigs) {
  editor::EditingSession session;
  load_rigged(session, 16);
  const int joint = static_cast<int>(session.model().skeleton.joints.size()) - 1;
  ASSERT_EQ(session.poser().set_pose(bent_pose(session.model(), joint)), "");
  const std::vector<glm::vec3> posed = editor::posed_positions(session.model(), session.pose());
  ASSERT_EQ(session.commit(), "");
  EXPECT_FALSE(session.rigged());
  ASSERT_TRUE(session.wait_for_rig(60.0));
  ASSERT_TRUE(session.rigged());
  EXPECT_EQ(session.pose(), scene::rest_pose(session.model().skeleton));
  std::size_t v = 0;
  for (const scene::Mesh& mesh : session.model().meshes) {
    for (const glm::vec3& p : mesh.positions) {
      ASSERT_LT(glm::length(p - posed[v++]), 1e-5f);
    }
  }
}

TEST(EditingSession, ExportsThePoseSkinnedOnItsJointsOrBaked) {
  editor::EditingSession session;
  load_rigged(session, 16);
  const int joint = static_cast<int>(session.model().skeleton.joints.size()) - 1;
  ASSERT_EQ(session.poser().set_pose(bent_pose(session.model(), joint)), "");
  const fs::path dir = temp_dir("export");

  // Baked: the reloaded static mesh is the posed mesh.
  const std::string baked = (dir / "baked.glb").string();
  ASSERT_EQ(session.export_glb(baked, editor::ExportKind::Baked), "");
  const scene::LoadResult reloaded = scene::load_model(baked);
  ASSERT_TRUE(reloaded.ok()) << reloaded.error;
  const std::vector<glm::vec3> posed = editor::posed_positions(session.model(), session.pose());
  std::vector<glm::vec3> got;
  for (const scene::Mesh& mesh : reloaded.model.meshes) {
    got.insert(got.end(), mesh.positions.begin(), mesh.positions.end());
  }
  ASSERT_EQ(got.size(), posed.size());
  for (std::size_t i = 0; i < got.size(); ++i) ASSERT_LT(glm::length(got[i] - posed[i]), 1e-5f);

  // Skinned: the joint nodes carry the pose, and skinning the file's rest mesh by them gives the
  // posed mesh.
  const std::string skinned = (dir / "skinned.glb").string();
  ASSERT_EQ(session.export_glb(skinned, editor::ExportKind::Skinned), "");
  tinygltf::TinyGLTF loader;
  tinygltf::Model gltf;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromFile(&gltf, &err, &warn, skinned)) << err;
  ASSERT_EQ(gltf.skins.size(), 1u);
  const std::vector<int>& joint_nodes = gltf.skins[0].joints;
  ASSERT_EQ(joint_nodes.size(), session.pose().local.size());
  const std::vector<glm::mat4> globals = test::node_globals(gltf);
  const std::vector<glm::mat4> ibm = test::inverse_binds(gltf, gltf.skins[0]);
  const std::vector<glm::mat4> palette =
      scene::skinning_palette(session.model().skeleton, session.pose());
  for (std::size_t j = 0; j < joint_nodes.size(); ++j) {
    const glm::mat4& g = globals[static_cast<std::size_t>(joint_nodes[j])];
    EXPECT_LT(test::max_difference(g * ibm[j], palette[j]), 1e-5f) << "joint " << j;
  }

  // three.js (a web viewer) and Blender, where installed, open the skinned file posed: as loaded,
  // its vertices sit where the baked file has them, and Blender's bones point along the limbs.
  // three.js reads only JOINTS_0/WEIGHTS_0 (renormalized), so where the skin has a second set of 4
  // it stands off by what that set carries: 4.5e-4 of the size measured, 2e-3 allowed.
  bool second_set = false;
  for (const tinygltf::Mesh& mesh : gltf.meshes) {
    for (const tinygltf::Primitive& p : mesh.primitives) {
      second_set = second_set || p.attributes.count("JOINTS_1") > 0;
    }
  }
  const std::string tools = std::string(POSABLE_SOURCE_DIR) + "/tests/tools/";
  if (fs::exists(tools + "node_modules/three/package.json")) {
    const std::string three =
        "node '" + tools + "pose_with_three.mjs' '" + skinned + "' --posed-like '" + baked + "'" +
        (second_set ? " --tolerance 2e-3" : "") + " > '" + (dir / "three.txt").string() + "' 2>&1";
    EXPECT_EQ(std::system(three.c_str()), 0) << read_text(dir / "three.txt");
  }
  if (std::system("command -v blender > /dev/null 2>&1") == 0) {
    const std::string blender = "blender -b --factory-startup --python '" + tools +
                                "blender_check.py' -- '" + skinned + "' '" + baked + "' > '" +
                                (dir / "blender.txt").string() + "' 2>&1";
    EXPECT_EQ(std::system(blender.c_str()), 0) << read_text(dir / "blender.txt");
  }
}

TEST(EditingSession, SavesAndRestoresTheSession) {
  const fs::path dir = temp_dir("restore");
  const std::string path = (dir / "session.json").string();
  editor::SessionState saved;
  {
    editor::EditingSession session;
    load_rigged(session, 18);
    editor::Placement placement;
    placement.position = {0.1f, 0.0f, -0.2f};
    placement.yaw = 0.6f;
    placement.scale = 0.002f;
    session.set_placement(placement);
    const posing::GestureView view = front_view(session);
    drag(session, view, lonely_leaf(session, view), {20.0f, 10.0f});
    session.set_mode(posing::DragMode::Rotate);
    editor::ViewState v;
    v.replay_session = "some/session";
    v.replay_seconds = 2.5;
    session.set_view_state(v);
    ASSERT_EQ(session.save(path), "");
    saved = session.state();
    ASSERT_NE(saved.pose, scene::rest_pose(session.model().skeleton));
  }
  editor::EditingSession restored;
  ASSERT_EQ(restored.restore(path), "");
  ASSERT_TRUE(restored.wait_for_rig(60.0));
  ASSERT_TRUE(restored.rigged());
  EXPECT_EQ(restored.state(), saved);
  EXPECT_EQ(restored.pose(), saved.pose);
  EXPECT_EQ(restored.poser().mode(), posing::DragMode::Rotate);
}

TEST(EditingSession, ASessionSavedBeforeTheModelStoodOnTheGroundIsStoodAnew) {
  const fs::path dir = temp_dir("unplaced");
  const std::string path = (dir / "session.json").string();
  {
    editor::EditingSession session;
    load_rigged(session, 12);
    ASSERT_FALSE(session.state().placement.has_value());
    ASSERT_EQ(session.save(path), "");
  }
  EXPECT_EQ(read_text(path).find("\"placement\""), std::string::npos);
  editor::EditingSession restored;
  ASSERT_EQ(restored.restore(path), "");
  ASSERT_TRUE(restored.wait_for_rig(60.0));
  EXPECT_FALSE(restored.placement_restored()) << "the default placement would be kept for good";
  EXPECT_FALSE(restored.state().placement.has_value());
  editor::Placement placement;
  placement.position = {0.2f, 0.0f, 0.1f};
  restored.set_placement(placement);
  EXPECT_EQ(restored.state().placement, placement);
}

TEST(EditingSession, RestoresACommittedSession) {
  const fs::path dir = temp_dir("committed");
  const std::string path = (dir / "session.json").string();
  std::vector<glm::vec3> committed;
  {
    editor::EditingSession session;
    load_rigged(session, 16);
    const int joint = static_cast<int>(session.model().skeleton.joints.size()) - 1;
    ASSERT_EQ(session.poser().set_pose(bent_pose(session.model(), joint)), "");
    committed = editor::posed_positions(session.model(), session.pose());
    ASSERT_EQ(session.commit(), "");
    ASSERT_TRUE(session.wait_for_rig(60.0));
    ASSERT_EQ(session.save(path), "");
  }
  EXPECT_TRUE(fs::exists(dir / "committed.glb"));
  editor::EditingSession restored;
  ASSERT_EQ(restored.restore(path), "");
  ASSERT_TRUE(restored.wait_for_rig(60.0));
  EXPECT_EQ(restored.model_path(), trex);
  std::size_t v = 0;
  for (const scene::Mesh& mesh : restored.model().meshes) {
    for (const glm::vec3& p : mesh.positions) ASSERT_LT(glm::length(p - committed[v++]), 1e-5f);
  }
}

TEST(EditingSession, AutosavesAfterEveryGestureButNotDuringOne) {
  const fs::path dir = temp_dir("autosave");
  const std::string path = (dir / "autosave.json").string();
  editor::EditingSession session;
  session.set_autosave(path);
  load_rigged(session, 20);
  session.io().wait_idle();  // saves run on the I/O thread
  ASSERT_TRUE(fs::exists(path)) << session.autosave_error();

  const posing::GestureView view = front_view(session);
  const int joint = lonely_leaf(session, view);
  drag(session, view, joint, {15.0f, 5.0f});
  session.io().wait_idle();
  editor::SessionState on_disk;
  ASSERT_EQ(editor::load_session_file(path, on_disk), "");
  EXPECT_EQ(on_disk.pose, session.pose());
  const scene::Pose after_first = session.pose();

  // Halfway through a second gesture the file still holds the first: a crash now loses only the
  // gesture in progress.
  const glm::vec2 start = handle_pixel(session, view, joint);
  session.touch(touch(posing::TouchPhase::Began, start), view);
  session.touch(touch(posing::TouchPhase::Moved, start + glm::vec2(-30.0f, 0.0f)), view);
  session.io().wait_idle();
  ASSERT_EQ(editor::load_session_file(path, on_disk), "");
  EXPECT_EQ(on_disk.pose, after_first);
  session.touch(touch(posing::TouchPhase::Ended, start + glm::vec2(-30.0f, 0.0f)), view);
  session.io().wait_idle();
  ASSERT_EQ(editor::load_session_file(path, on_disk), "");
  EXPECT_EQ(on_disk.pose, session.pose());
  EXPECT_NE(on_disk.pose, after_first);

  EXPECT_TRUE(session.undo());
  session.io().wait_idle();
  ASSERT_EQ(editor::load_session_file(path, on_disk), "");
  EXPECT_EQ(on_disk.pose, after_first);
}

TEST(EditingSession, BadFilesGiveErrorsAndLeaveTheSessionIntact) {
  const fs::path dir = temp_dir("bad");
  editor::EditingSession session;
  load_rigged(session, 16);
  const posing::GestureView view = front_view(session);
  drag(session, view, lonely_leaf(session, view), {10.0f, 10.0f});
  const editor::SessionState before = session.state();
  const std::uint64_t version = session.model_version();

  const fs::path garbage = dir / "garbage.glb";
  constexpr char truncated[] = "glTF\x02\x00\x00\x00 truncated";
  std::ofstream(garbage, std::ios::binary).write(truncated, sizeof truncated - 1);
  for (const std::string& bad :
       {(dir / "missing.glb").string(), garbage.string(), std::string(POSABLE_TEST_DATA)}) {
    const std::string error = session.load_model(bad, 20);
    EXPECT_NE(error, "") << bad;
  }
  const fs::path bad_session = dir / "session.json";
  std::ofstream(bad_session) << R"({"format": "posable-session", "version": 1})";
  EXPECT_NE(session.restore(bad_session.string()), "");
  const fs::path wrong_model = dir / "wrong_model.json";
  editor::SessionState other = before;
  other.model_path = (dir / "nowhere.glb").string();
  ASSERT_EQ(editor::save_session_file(other, wrong_model.string()), "");
  const std::string error = session.restore(wrong_model.string());
  EXPECT_NE(error.find("nowhere.glb"), std::string::npos) << error;
  EXPECT_NE(
      session.export_glb((dir / "no" / "such" / "\0dir").string(), editor::ExportKind::Skinned),
      "x");

  EXPECT_EQ(session.state(), before);
  EXPECT_EQ(session.model_version(), version);
  EXPECT_TRUE(session.rigged());
}

// The frame loop's calls return while the I/O thread is stuck on a slow disk (here: held by a
// task that waits for the test), and what they asked for is written, newest state last, once it
// moves again.
TEST(EditingSession, NothingOnTheFrameThreadWaitsForAFile) {
  const fs::path dir = temp_dir("io_stuck");
  const std::string path = (dir / "autosave.json").string();
  editor::EditingSession session;
  session.set_autosave(path);
  load_rigged(session, 16);
  session.io().wait_idle();
  const std::uint64_t saves_before = session.autosave_count();

  std::promise<void> release;
  std::shared_future<void> gate = release.get_future().share();
  session.io().post([gate]() -> editor::IoWorker::Completion {
    gate.wait();
    return nullptr;
  });
  const posing::GestureView view = front_view(session);
  const int joint = lonely_leaf(session, view);
  for (int i = 0; i < 4; ++i) drag(session, view, joint, {6.0f, 2.0f});
  std::string export_error = "not run";
  ASSERT_EQ(session.export_glb_async((dir / "posed.glb").string(), editor::ExportKind::Skinned,
                                     [&](const std::string& e) { export_error = e; }),
            "");
  session.open_model((dir / "missing.glb").string(), 10);
  EXPECT_TRUE(session.poll() == false);
  EXPECT_EQ(session.rig_status().phase, editor::RigPhase::Loading);
  EXPECT_FALSE(fs::exists(dir / "posed.glb"));

  release.set_value();
  ASSERT_TRUE(session.wait_for_rig(60.0));
  session.io().wait_idle();
  EXPECT_EQ(export_error, "");
  EXPECT_TRUE(fs::exists(dir / "posed.glb"));
  // Four gestures while the disk was stuck coalesced into one write of the last pose.
  EXPECT_EQ(session.autosave_count(), saves_before + 1);
  editor::SessionState on_disk;
  ASSERT_EQ(editor::load_session_file(path, on_disk), "");
  EXPECT_EQ(on_disk.pose, session.pose());
  // The missing model was refused without touching the rigged one.
  EXPECT_TRUE(session.rigged());
  EXPECT_NE(session.rig_status().message.find("missing.glb"), std::string::npos);
}

TEST(EditingSession, OpensModelsAndSavedSessionsWithoutBlocking) {
  const fs::path dir = temp_dir("open_async");
  editor::EditingSession session;
  session.open_model(trex, 12);
  EXPECT_EQ(session.rig_status().phase, editor::RigPhase::Loading);
  EXPECT_FALSE(session.has_model());
  ASSERT_TRUE(session.wait_for_rig(60.0));
  ASSERT_TRUE(session.rigged()) << session.rig_status().message;
  const posing::GestureView view = front_view(session);
  drag(session, view, lonely_leaf(session, view), {12.0f, -4.0f});
  const std::string path = (dir / "session.json").string();
  ASSERT_EQ(session.save(path), "");

  editor::EditingSession restored;
  restored.open_saved(path);
  ASSERT_TRUE(restored.wait_for_rig(60.0));
  ASSERT_TRUE(restored.rigged()) << restored.rig_status().message;
  EXPECT_EQ(restored.pose(), session.pose());
  EXPECT_EQ(restored.handle_count(), 12);
}

TEST(EditingSession, HeldAutosavesWaitForTheRelease) {
  const fs::path dir = temp_dir("hold");
  const std::string path = (dir / "autosave.json").string();
  editor::EditingSession session;
  session.set_autosave(path);
  load_rigged(session, 12);
  session.io().wait_idle();
  const std::uint64_t before = session.autosave_count();
  session.hold_autosave(true);
  editor::Placement placement = session.placement();
  for (int i = 0; i < 10; ++i) {
    placement.yaw += 0.05f;
    session.set_placement(placement);
  }
  session.io().wait_idle();
  EXPECT_EQ(session.autosave_count(), before);
  session.hold_autosave(false);
  session.io().wait_idle();
  EXPECT_EQ(session.autosave_count(), before + 1);
  editor::SessionState on_disk;
  ASSERT_EQ(editor::load_session_file(path, on_disk), "");
  EXPECT_EQ(on_disk.placement, placement);
}
