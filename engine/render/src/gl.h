#pragma once
// The GL entry points the renderer uses, loaded at run time through a proc-address function, so
// the same code runs on a GLES 3.0 context (EGL, phones) and a desktop GL 3.3 core context (GLFW,
// EGL). Only the common subset of both APIs is listed. Private to posable::render.

#define GL_GLES_PROTOTYPES 0
#include <GLES3/gl3.h>

#include <string>

namespace posable::render::detail {

// X-macro: (name, PFN type).
#define POSABLE_GL_FUNCTIONS(X)                                    \
  X(GetError, PFNGLGETERRORPROC)                                   \
  X(GetString, PFNGLGETSTRINGPROC)                                 \
  X(GetStringi, PFNGLGETSTRINGIPROC)                               \
  X(GetIntegerv, PFNGLGETINTEGERVPROC)                             \
  X(Viewport, PFNGLVIEWPORTPROC)                                   \
  X(Scissor, PFNGLSCISSORPROC)                                     \
  X(ClearColor, PFNGLCLEARCOLORPROC)                               \
  X(Clear, PFNGLCLEARPROC)                                         \
  X(Enable, PFNGLENABLEPROC)                                       \
  X(Disable, PFNGLDISABLEPROC)                                     \
  X(DepthFunc, PFNGLDEPTHFUNCPROC)                                 \
  X(DepthMask, PFNGLDEPTHMASKPROC)                                 \
  X(ColorMask, PFNGLCOLORMASKPROC)                                 \
  X(BlendFunc, PFNGLBLENDFUNCPROC)                                 \
  X(BlendFuncSeparate, PFNGLBLENDFUNCSEPARATEPROC)                 \
  X(BlendEquation, PFNGLBLENDEQUATIONPROC)                         \
  X(CullFace, PFNGLCULLFACEPROC)                                   \
  X(CreateShader, PFNGLCREATESHADERPROC)                           \
  X(ShaderSource, PFNGLSHADERSOURCEPROC)                           \
  X(CompileShader, PFNGLCOMPILESHADERPROC)                         \
  X(GetShaderiv, PFNGLGETSHADERIVPROC)                             \
  X(GetShaderInfoLog, PFNGLGETSHADERINFOLOGPROC)                   \
  X(DeleteShader, PFNGLDELETESHADERPROC)                           \
  X(CreateProgram, PFNGLCREATEPROGRAMPROC)                         \
  X(AttachShader, PFNGLATTACHSHADERPROC)                           \
  X(LinkProgram, PFNGLLINKPROGRAMPROC)                             \
  X(GetProgramiv, PFNGLGETPROGRAMIVPROC)                           \
  X(GetProgramInfoLog, PFNGLGETPROGRAMINFOLOGPROC)                 \
  X(DeleteProgram, PFNGLDELETEPROGRAMPROC)                         \
  X(UseProgram, PFNGLUSEPROGRAMPROC)                               \
  X(GetUniformLocation, PFNGLGETUNIFORMLOCATIONPROC)               \
  X(Uniform1i, PFNGLUNIFORM1IPROC)                                 \
  X(Uniform1f, PFNGLUNIFORM1FPROC)                                 \
  X(Uniform2fv, PFNGLUNIFORM2FVPROC)                               \
  X(Uniform3fv, PFNGLUNIFORM3FVPROC)                               \
  X(Uniform4fv, PFNGLUNIFORM4FVPROC)                               \
  X(UniformMatrix3fv, PFNGLUNIFORMMATRIX3FVPROC)                   \
  X(UniformMatrix4fv, PFNGLUNIFORMMATRIX4FVPROC)                   \
  X(TransformFeedbackVaryings, PFNGLTRANSFORMFEEDBACKVARYINGSPROC) \
  X(BeginTransformFeedback, PFNGLBEGINTRANSFORMFEEDBACKPROC)       \
  X(EndTransformFeedback, PFNGLENDTRANSFORMFEEDBACKPROC)           \
  X(BindBufferBase, PFNGLBINDBUFFERBASEPROC)                       \
  X(GenBuffers, PFNGLGENBUFFERSPROC)                               \
  X(DeleteBuffers, PFNGLDELETEBUFFERSPROC)                         \
  X(BindBuffer, PFNGLBINDBUFFERPROC)                               \
  X(BufferData, PFNGLBUFFERDATAPROC)                               \
  X(BufferSubData, PFNGLBUFFERSUBDATAPROC)                         \
  X(MapBufferRange, PFNGLMAPBUFFERRANGEPROC)                       \
  X(UnmapBuffer, PFNGLUNMAPBUFFERPROC)                             \
  X(GenVertexArrays, PFNGLGENVERTEXARRAYSPROC)                     \
  X(DeleteVertexArrays, PFNGLDELETEVERTEXARRAYSPROC)               \
  X(BindVertexArray, PFNGLBINDVERTEXARRAYPROC)                     \
  X(EnableVertexAttribArray, PFNGLENABLEVERTEXATTRIBARRAYPROC)     \
  X(DisableVertexAttribArray, PFNGLDISABLEVERTEXATTRIBARRAYPROC)   \
  X(VertexAttribPointer, PFNGLVERTEXATTRIBPOINTERPROC)             \
  X(VertexAttribIPointer, PFNGLVERTEXATTRIBIPOINTERPROC)           \
  X(VertexAttribDivisor, PFNGLVERTEXATTRIBDIVISORPROC)             \
  X(VertexAttrib4f, PFNGLVERTEXATTRIB4FPROC)                       \
  X(VertexAttribI4ui, PFNGLVERTEXATTRIBI4UIPROC)                   \
  X(DrawArrays, PFNGLDRAWARRAYSPROC)                               \
  X(DrawElements, PFNGLDRAWELEMENTSPROC)                           \
  X(DrawArraysInstanced, PFNGLDRAWARRAYSINSTANCEDPROC)             \
  X(DrawElementsInstanced, PFNGLDRAWELEMENTSINSTANCEDPROC)         \
  X(GenTextures, PFNGLGENTEXTURESPROC)                             \
  X(DeleteTextures, PFNGLDELETETEXTURESPROC)                       \
  X(BindTexture, PFNGLBINDTEXTUREPROC)                             \
  X(ActiveTexture, PFNGLACTIVETEXTUREPROC)                         \
  X(TexImage2D, PFNGLTEXIMAGE2DPROC)                               \
  X(TexSubImage2D, PFNGLTEXSUBIMAGE2DPROC)                         \
  X(TexParameteri, PFNGLTEXPARAMETERIPROC)                         \
  X(PixelStorei, PFNGLPIXELSTOREIPROC)                             \
  X(GenerateMipmap, PFNGLGENERATEMIPMAPPROC)                       \
  X(GenFramebuffers, PFNGLGENFRAMEBUFFERSPROC)                     \
  X(DeleteFramebuffers, PFNGLDELETEFRAMEBUFFERSPROC)               \
  X(BindFramebuffer, PFNGLBINDFRAMEBUFFERPROC)                     \
  X(FramebufferTexture2D, PFNGLFRAMEBUFFERTEXTURE2DPROC)           \
  X(FramebufferRenderbuffer, PFNGLFRAMEBUFFERRENDERBUFFERPROC)     \
  X(CheckFramebufferStatus, PFNGLCHECKFRAMEBUFFERSTATUSPROC)       \
  X(GenRenderbuffers, PFNGLGENRENDERBUFFERSPROC)                   \
  X(DeleteRenderbuffers, PFNGLDELETERENDERBUFFERSPROC)             \
  X(BindRenderbuffer, PFNGLBINDRENDERBUFFERPROC)                   \
  X(RenderbufferStorage, PFNGLRENDERBUFFERSTORAGEPROC)             \
  X(ReadPixels, PFNGLREADPIXELSPROC)                               \
  X(Finish, PFNGLFINISHPROC)                                       \
  X(Flush, PFNGLFLUSHPROC)

/// The loaded entry points of one context (function pointers may differ between contexts).
struct Gl {
#define POSABLE_GL_MEMBER(name, type) type name = nullptr;
  POSABLE_GL_FUNCTIONS(POSABLE_GL_MEMBER)
#undef POSABLE_GL_MEMBER

  bool gles = false;  // a GLES context (else desktop GL core)

  /// Loads every entry point through `get_proc`; returns an error naming the first missing one.
  std::string load(void* (*get_proc)(const char*));
};

/// "GL_INVALID_ENUM" etc. for a glGetError code.
const char* gl_error_name(GLenum error);

/// The first GL error pending ("" when none) as "<name> while <where>"; clears the others.
std::string take_error(const Gl& gl, const std::string& where);

}  // namespace posable::render::detail
