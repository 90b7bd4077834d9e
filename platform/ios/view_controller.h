#pragma once
// The app's one view controller: it owns the GL view, the display link, the ARKit session and the
// app core, and turns UIKit's calls into the lifecycle's (mobile/ios_lifecycle.h), whose steps it
// carries out. Everything it decides is decided there, in plain C++ tested on the desktop.
//
// Thread: the main thread (UIKit's, and the GL thread of the app core).

#import <UIKit/UIKit.h>

@interface PosableViewController : UIViewController
@end
