// Posable for iOS: the application delegate opens one window with the app's view controller;
// the view controller does the rest (view_controller.h).
// Written for -Wall -Wextra -Wpedantic -Wold-style-cast -Werror and ARC.
#import <UIKit/UIKit.h>

#import "view_controller.h"

@interface PosableAppDelegate : UIResponder <UIApplicationDelegate>
@property(nonatomic, strong) UIWindow* window;
@end

@implementation PosableAppDelegate

- (BOOL)application:(UIApplication*)application
    didFinishLaunchingWithOptions:(NSDictionary<UIApplicationLaunchOptionsKey, id>*)options {
  (void)application;
  (void)options;
  self.window = [[UIWindow alloc] initWithFrame:UIScreen.mainScreen.bounds];
  self.window.rootViewController = [[PosableViewController alloc] init];
  [self.window makeKeyAndVisible];
  return YES;
}

@end

int main(int argc, char* argv[]) {
  @autoreleasepool {
    return UIApplicationMain(argc, argv, nil, NSStringFromClass([PosableAppDelegate class]));
  }
}
