#pragma once
// A UIView whose layer takes OpenGL ES 3.0 (CAEAGLLayer), with the framebuffer the app core draws
// into: a colour renderbuffer on the layer and a 24-bit depth renderbuffer, remade when the
// view's size changes. EAGL is deprecated on iOS but supported; it keeps the one GLES 3.0 code
// path of the renderer (the choice is explained in platform/README.md).
//
// Thread: the main thread.

#import <UIKit/UIKit.h>

@interface PosableGLView : UIView

/// Makes the GLES 3.0 context, current, and the framebuffer at the view's size. NO (and
/// `error` says why) when the device has no GLES 3.0.
- (BOOL)makeContext:(NSString* _Nullable* _Nonnull)error;
/// Deletes the framebuffer and the context.
- (void)dropContext;
/// Makes the context current and binds the framebuffer (remade first if the size changed);
/// NO when there is nothing to draw into.
- (BOOL)bindForFrame;
/// Shows the frame.
- (void)present;
/// Waits until the GPU has done everything asked (before going to the background).
- (void)finish;
/// The framebuffer's size in pixels.
@property(nonatomic, readonly) CGSize pixelSize;

@end
