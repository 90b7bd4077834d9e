// Written for -Wall -Wextra -Wpedantic -Wold-style-cast -Werror and ARC: no C-style casts, no casts
// between Objective-C and C pointers.
#import "view_controller.h"

#import <ARKit/ARKit.h>
#import <QuartzCore/QuartzCore.h>
#import <UniformTypeIdentifiers/UniformTypeIdentifiers.h>
#include <app/app.h>
#include <ar/arkit_frames.h>
#include <ar/arkit_source.h>
#include <dlfcn.h>
#include <fcntl.h>
#include <mobile/exports.h>
#include <mobile/ios_lifecycle.h>
#include <mobile/ios_touches.h>
#include <mobile/phone_folders.h>
#include <mobile/phone_panel.h>
#include <mobile/picked_file.h>
#include <mobile/screen_density.h>
#include <mobile/view_geometry.h>
#include <sys/utsname.h>
#include <unistd.h>

#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#import "gl_view.h"

namespace {

using posable::mobile::Action;
using posable::mobile::IosTouchPhase;

// The plain C++ side names UIKit's values itself.
static_assert(static_cast<int>(UITouchPhaseBegan) == static_cast<int>(IosTouchPhase::Began));
static_assert(static_cast<int>(UITouchPhaseMoved) == static_cast<int>(IosTouchPhase::Moved));
static_assert(static_cast<int>(UITouchPhaseStationary) ==
              static_cast<int>(IosTouchPhase::Stationary));
static_assert(static_cast<int>(UITouchPhaseEnded) == static_cast<int>(IosTouchPhase::Ended));
static_assert(static_cast<int>(UITouchPhaseCancelled) ==
              static_cast<int>(IosTouchPhase::Cancelled));
static_assert(static_cast<int>(UIInterfaceOrientationLandscapeRight) ==
              static_cast<int>(posable::ar::InterfaceOrientation::LandscapeRight));
static_assert(static_cast<int>(UIInterfaceOrientationPortraitUpsideDown) ==
              static_cast<int>(posable::ar::InterfaceOrientation::PortraitUpsideDown));

// GL entry points come from OpenGLES.framework, which exports every one.
void* get_proc(const char* name) { return dlsym(RTLD_DEFAULT, name); }

std::string to_std(NSString* s) { return s != nil ? std::string(s.UTF8String) : std::string(); }
NSString* to_ns(const std::string& s) { return [NSString stringWithUTF8String:s.c_str()]; }

// The model identifier ("iPhone14,5"); the simulator says which device it plays.
std::string model_identifier() {
  if (const char* simulated = std::getenv("SIMULATOR_MODEL_IDENTIFIER")) return simulated;
  utsname u{};
  uname(&u);
  return u.machine;
}

std::string folder(NSSearchPathDirectory directory, const char* below) {
  NSURL* url = [NSFileManager.defaultManager URLsForDirectory:directory inDomains:NSUserDomainMask]
                   .firstObject;
  std::string path = to_std(url.path);
  if (below[0] != '\0') path += std::string("/") + below;
  return path;
}

// The app's folders: the bundle's assets, the state and picked copies in Application Support,
// the exports in Documents (UIFileSharingEnabled: the Files app shows them).
posable::mobile::PhoneFolders ios_folders() {
  posable::mobile::PhoneFolders f;
  f.assets = to_std(NSBundle.mainBundle.resourcePath) + "/assets";
  f.state = folder(NSApplicationSupportDirectory, "Posable/state");
  f.picked = folder(NSApplicationSupportDirectory, "Posable/picked");
  f.exports = folder(NSDocumentDirectory, "");
  return f;
}

}  // namespace

@interface PosableViewController () <ARSessionDelegate, UIDocumentPickerDelegate>
@end

@implementation PosableViewController {
  PosableGLView* _glView;
  CADisplayLink* _displayLink;
  ARSession* _session;
  std::unique_ptr<posable::mobile::IosLifecycle> _lifecycle;
  posable::mobile::IosTouches _touches;
  posable::mobile::PhoneFolders _folders;
  std::unique_ptr<posable::app::App> _app;
  std::string _startProblem;
  BOOL _pickRequested;
  BOOL _shareRequested;
}

- (void)loadView {
  _glView = [[PosableGLView alloc] initWithFrame:UIScreen.mainScreen.bounds];
  self.view = _glView;
}

- (BOOL)prefersStatusBarHidden {
  return YES;
}

- (BOOL)prefersHomeIndicatorAutoHidden {
  return YES;
}

- (void)viewDidLoad {
  [super viewDidLoad];
  _folders = ios_folders();
  _startProblem = posable::mobile::make_folders(_folders);
  _lifecycle = std::make_unique<posable::mobile::IosLifecycle>(
      ARWorldTrackingConfiguration.isSupported == YES);

  NSNotificationCenter* center = NSNotificationCenter.defaultCenter;
  [center addObserver:self
             selector:@selector(becameActive)
                 name:UIApplicationDidBecomeActiveNotification
               object:nil];
  [center addObserver:self
             selector:@selector(resigningActive)
                 name:UIApplicationWillResignActiveNotification
               object:nil];
  [center addObserver:self
             selector:@selector(enteredBackground)
                 name:UIApplicationDidEnterBackgroundNotification
               object:nil];
  [center addObserver:self
             selector:@selector(enteringForeground)
                 name:UIApplicationWillEnterForegroundNotification
               object:nil];
  [center addObserver:self
             selector:@selector(terminating)
                 name:UIApplicationWillTerminateNotification
               object:nil];

  _displayLink = [CADisplayLink displayLinkWithTarget:self selector:@selector(frame:)];
  _displayLink.paused = YES;
  [_displayLink addToRunLoop:NSRunLoop.mainRunLoop forMode:NSRunLoopCommonModes];
  [self run:_lifecycle->view_loaded()];
}

- (void)viewDidAppear:(BOOL)animated {
  [super viewDidAppear:animated];
  [self run:_lifecycle->view_appeared()];
}

- (void)viewWillDisappear:(BOOL)animated {
  [super viewWillDisappear:animated];
  [self run:_lifecycle->view_disappearing()];
}

- (void)becameActive {
  [self run:_lifecycle->became_active()];
}
- (void)resigningActive {
  [self run:_lifecycle->resigning_active()];
}
- (void)enteredBackground {
  [self run:_lifecycle->entered_background()];
}
- (void)enteringForeground {
  [self run:_lifecycle->entering_foreground()];
}
- (void)terminating {
  [self run:_lifecycle->terminating()];
}

// Carries out the lifecycle's steps in order, then starts or stops the display link.
- (void)run:(const posable::mobile::Steps&)steps {
  for (const posable::mobile::Step& step : steps) [self runStep:step];
  const bool drawing = _lifecycle->drawing();
  if (!drawing && !_displayLink.paused) [_glView finish];  // no GL work left for the background
  _displayLink.paused = drawing ? NO : YES;
}

- (void)runStep:(const posable::mobile::Step&)step {
  switch (step.action) {
    case Action::MakeContext: {
      NSString* error = nil;
      const BOOL ok = [_glView makeContext:&error];
      [self run:_lifecycle->context_made(ok == YES, to_std(error))];
      break;
    }
    case Action::DropContext:
      [_glView dropContext];
      break;
    case Action::CreateApp:
      [self createApp];
      break;
    case Action::SurfaceCreated: {
      const std::string error = _app->surface_created(&get_proc);
      [self run:_lifecycle->app_ready(error.empty(), error)];
      break;
    }
    case Action::SurfaceLost:
      _app->surface_lost();
      break;
    case Action::PauseApp: {
      std::vector<posable::posing::TouchEvent> cancelled;
      _touches.cancel_all(CACurrentMediaTime(), cancelled);
      for (const posable::posing::TouchEvent& e : cancelled) _app->touch(e);
      _app->pause();
      break;
    }
    case Action::ResumeApp:
      _app->resume();
      break;
    case Action::Shutdown:
      _app->shutdown();
      _app.reset();
      break;
    case Action::CreateSession:
      _session = [[ARSession alloc] init];
      _session.delegate = self;
      [self run:_lifecycle->session_created(true)];
      break;
    case Action::AttachSource:
      // The captured image's YCbCr planes, the pixel buffer retained while a frame points into
      // it; the renderer uploads them and turns them into RGB in its shader.
      _app->set_source(posable::ar::ArkitSource::create(_session, posable::ar::ImageDelivery::Yuv));
      break;
    case Action::ResumeSession: {
      ARWorldTrackingConfiguration* configuration = [[ARWorldTrackingConfiguration alloc] init];
      configuration.planeDetection = ARPlaneDetectionHorizontal;
      configuration.lightEstimationEnabled = YES;
      [_session runWithConfiguration:configuration];
      break;
    }
    case Action::PauseSession:
      [_session pause];
      break;
    case Action::DestroySession:
      _session.delegate = nil;
      _session = nil;
      break;
    case Action::ShowMessage:
      [self tell:step.message];
      break;
    default:  // Android's
      break;
  }
}

- (void)createApp {
  posable::app::Host host = posable::mobile::phone_host(_folders, &get_proc);
  posable::mobile::PhonePanel panel;
  // Not from inside the frame: UIKit presents them after it.
  __weak PosableViewController* weakSelf = self;
  panel.pick_model = [weakSelf] {
    PosableViewController* strongSelf = weakSelf;
    if (strongSelf != nil) strongSelf->_pickRequested = YES;
  };
  panel.share_last_export = [weakSelf] {
    PosableViewController* strongSelf = weakSelf;
    if (strongSelf != nil) strongSelf->_shareRequested = YES;
  };
  host.extra_panel = posable::mobile::phone_panel(std::move(panel));
  std::string error;
  _app =
      posable::app::App::create(std::move(host), posable::mobile::phone_options(_folders), error);
  [self run:_lifecycle->app_ready(_app != nullptr, "Posable cannot start: " + error)];
  if (_app && !_startProblem.empty()) [self tell:_startProblem];
}

- (void)tell:(const std::string&)message {
  NSLog(@"posable: %s", message.c_str());
  if (_app) {
    _app->show_message(message);
    return;
  }
  UIAlertController* alert =
      [UIAlertController alertControllerWithTitle:@"Posable"
                                          message:to_ns(message)
                                   preferredStyle:UIAlertControllerStyleAlert];
  [alert addAction:[UIAlertAction actionWithTitle:@"OK"
                                            style:UIAlertActionStyleDefault
                                          handler:nil]];
  [self presentViewController:alert animated:YES completion:nil];
}

- (void)frame:(CADisplayLink*)link {
  (void)link;
  if (!_lifecycle->drawing() || !_app || [_glView bindForFrame] == NO) return;
  const CGFloat scale = _glView.contentScaleFactor;
  const CGSize size = _glView.pixelSize;
  posable::app::FrameInput input;
  input.view_size = {static_cast<int>(size.width), static_cast<int>(size.height)};
  input.time = CACurrentMediaTime();
  input.pixels_per_mm = posable::mobile::ios_pixels_per_mm(
      model_identifier(), UIDevice.currentDevice.userInterfaceIdiom == UIUserInterfaceIdiomPad,
      static_cast<float>(UIScreen.mainScreen.nativeScale), static_cast<float>(scale));
  if (_session != nil) {
    const UIInterfaceOrientation orientation = self.view.window.windowScene.interfaceOrientation;
    input.display_rotation = posable::ar::arkit_image_rotation(
        static_cast<posable::ar::InterfaceOrientation>(static_cast<int>(orientation)));
  }
  const UIEdgeInsets insets = self.view.safeAreaInsets;
  input.safe_area = posable::mobile::ios_safe_area(
      static_cast<float>(insets.top), static_cast<float>(insets.left),
      static_cast<float>(insets.bottom), static_cast<float>(insets.right),
      static_cast<float>(scale));
  _app->frame(input);
  [_glView present];

  if (_pickRequested == YES) {
    _pickRequested = NO;
    [self pickModel];
  }
  if (_shareRequested == YES) {
    _shareRequested = NO;
    [self shareLastExport];
  }
}

// Touches: every UITouch of the event, with its radius.
- (void)deliver:(NSSet<UITouch*>*)touches {
  if (!_app) return;
  std::vector<posable::posing::TouchEvent> events;
  const float scale = static_cast<float>(_glView.contentScaleFactor);
  for (UITouch* touch in touches) {
    const CGPoint at = [touch locationInView:_glView];
    posable::mobile::IosTouch t;
    t.key = static_cast<std::uint64_t>(touch.hash);  // the object's address, stable per finger
    t.phase = static_cast<IosTouchPhase>(static_cast<int>(touch.phase));
    t.location = {static_cast<float>(at.x), static_cast<float>(at.y)};
    t.major_radius = static_cast<float>(touch.majorRadius);
    t.timestamp = touch.timestamp;
    _touches.convert(t, scale, events);
  }
  for (const posable::posing::TouchEvent& e : events) _app->touch(e);
}

- (void)touchesBegan:(NSSet<UITouch*>*)touches withEvent:(UIEvent*)event {
  (void)event;
  [self deliver:touches];
}
- (void)touchesMoved:(NSSet<UITouch*>*)touches withEvent:(UIEvent*)event {
  (void)event;
  [self deliver:touches];
}
- (void)touchesEnded:(NSSet<UITouch*>*)touches withEvent:(UIEvent*)event {
  (void)event;
  [self deliver:touches];
}
- (void)touchesCancelled:(NSSet<UITouch*>*)touches withEvent:(UIEvent*)event {
  (void)event;
  [self deliver:touches];
}

// The Files app's picker: a copy of the document, copied again into the app's own folder off the
// main thread, then opened.
- (void)pickModel {
  UIDocumentPickerViewController* picker =
      [[UIDocumentPickerViewController alloc] initForOpeningContentTypes:@[ UTTypeItem ]
                                                                  asCopy:YES];
  picker.delegate = self;
  [self presentViewController:picker animated:YES completion:nil];
}

- (void)documentPicker:(UIDocumentPickerViewController*)controller
    didPickDocumentsAtURLs:(NSArray<NSURL*>*)urls {
  (void)controller;
  NSURL* url = urls.firstObject;
  if (url == nil) return;
  const std::string path = url.fileSystemRepresentation;
  const std::string name = to_std(url.lastPathComponent);
  const std::string into = _folders.picked;
  [self tell:"copying " + posable::mobile::picked_file_name(name)];
  __weak PosableViewController* weakSelf = self;
  dispatch_async(dispatch_get_global_queue(QOS_CLASS_USER_INITIATED, 0), ^{
    std::string copied;
    std::string error;
    const int fd = open(path.c_str(), O_RDONLY);
    if (fd < 0) {
      error = "cannot open " + name;
    } else {
      error = posable::mobile::copy_picked_file(fd, name, into, copied);
      close(fd);
    }
    dispatch_async(dispatch_get_main_queue(), ^{
      PosableViewController* strongSelf = weakSelf;
      if (strongSelf == nil) return;
      if (!error.empty()) {
        [strongSelf tell:error];
      } else if (strongSelf->_app) {
        (void)strongSelf->_app->command(posable::app::command::OpenModel{copied});
      }
    });
  });
}

- (void)shareLastExport {
  const std::string path = posable::mobile::newest_export(_folders.exports);
  if (path.empty()) {
    [self tell:"Nothing to share yet: export the model or take a screenshot first."];
    return;
  }
  NSURL* url = [NSURL fileURLWithPath:to_ns(path)];
  UIActivityViewController* share = [[UIActivityViewController alloc] initWithActivityItems:@[ url ]
                                                                      applicationActivities:nil];
  // On an iPad the sheet is a popover and needs an anchor.
  share.popoverPresentationController.sourceView = self.view;
  share.popoverPresentationController.sourceRect =
      CGRectMake(CGRectGetMidX(self.view.bounds), CGRectGetMidY(self.view.bounds), 1, 1);
  [self presentViewController:share animated:YES completion:nil];
}

// ARKit stopped the session: the camera refused, or the configuration unsupported.
- (void)session:(ARSession*)session didFailWithError:(NSError*)error {
  (void)session;
  [self run:_lifecycle->session_failed("AR stopped: " + to_std(error.localizedDescription))];
}

@end
