// Written for -Wall -Wextra -Wpedantic -Wold-style-cast -Werror and ARC: no C-style casts.
#import "gl_view.h"

#import <OpenGLES/EAGL.h>
#import <OpenGLES/EAGLDrawable.h>
#import <OpenGLES/ES3/gl.h>
#import <QuartzCore/QuartzCore.h>

@implementation PosableGLView {
  EAGLContext* _context;
  GLuint _framebuffer;
  GLuint _color;
  GLuint _depth;
  GLint _width;
  GLint _height;
  CGSize _builtFor;  // the layer size (points) the renderbuffers were made for
}

+ (Class)layerClass {
  return [CAEAGLLayer class];
}

- (instancetype)initWithFrame:(CGRect)frame {
  self = [super initWithFrame:frame];
  if (self) {
    CAEAGLLayer* layer = static_cast<CAEAGLLayer*>(self.layer);
    layer.opaque = YES;
    layer.drawableProperties = @{
      kEAGLDrawablePropertyRetainedBacking : @NO,
      kEAGLDrawablePropertyColorFormat : kEAGLColorFormatRGBA8
    };
    // Every physical pixel (the Plus models downsample 3x to 2.6x: draw at the native scale).
    self.contentScaleFactor = UIScreen.mainScreen.nativeScale;
    self.multipleTouchEnabled = YES;
  }
  return self;
}

- (CGSize)pixelSize {
  return CGSizeMake(_width, _height);
}

- (BOOL)makeContext:(NSString* _Nullable* _Nonnull)error {
  _context = [[EAGLContext alloc] initWithAPI:kEAGLRenderingAPIOpenGLES3];
  if (_context == nil || ![EAGLContext setCurrentContext:_context]) {
    _context = nil;
    *error = @"This device has no OpenGL ES 3.0.";
    return NO;
  }
  [self buildFramebuffer];
  return YES;
}

- (void)deleteFramebuffer {
  if (_framebuffer != 0) glDeleteFramebuffers(1, &_framebuffer);
  if (_color != 0) glDeleteRenderbuffers(1, &_color);
  if (_depth != 0) glDeleteRenderbuffers(1, &_depth);
  _framebuffer = _color = _depth = 0;
  _width = _height = 0;
}

- (void)buildFramebuffer {
  [self deleteFramebuffer];
  _builtFor = self.bounds.size;
  glGenFramebuffers(1, &_framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, _framebuffer);
  glGenRenderbuffers(1, &_color);
  glBindRenderbuffer(GL_RENDERBUFFER, _color);
  [_context renderbufferStorage:GL_RENDERBUFFER fromDrawable:static_cast<CAEAGLLayer*>(self.layer)];
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, _color);
  glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_WIDTH, &_width);
  glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_HEIGHT, &_height);
  glGenRenderbuffers(1, &_depth);
  glBindRenderbuffer(GL_RENDERBUFFER, _depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, _width, _height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, _depth);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    NSLog(@"posable: the view's framebuffer is incomplete (%dx%d)", _width, _height);
    [self deleteFramebuffer];
  }
  glBindRenderbuffer(GL_RENDERBUFFER, _color);
}

- (void)dropContext {
  if (_context == nil) return;
  [EAGLContext setCurrentContext:_context];
  [self deleteFramebuffer];
  [EAGLContext setCurrentContext:nil];
  _context = nil;
}

- (BOOL)bindForFrame {
  if (_context == nil) return NO;
  [EAGLContext setCurrentContext:_context];
  if (!CGSizeEqualToSize(_builtFor, self.bounds.size) || _framebuffer == 0) {
    [self buildFramebuffer];
  }
  if (_framebuffer == 0 || _width <= 0 || _height <= 0) return NO;
  glBindFramebuffer(GL_FRAMEBUFFER, _framebuffer);
  return YES;
}

- (void)present {
  glBindRenderbuffer(GL_RENDERBUFFER, _color);
  [_context presentRenderbuffer:GL_RENDERBUFFER];
}

- (void)finish {
  if (_context == nil) return;
  [EAGLContext setCurrentContext:_context];
  glFinish();
}

@end
