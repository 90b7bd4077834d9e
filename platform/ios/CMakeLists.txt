# The iOS app, Posable.app: a thin Objective-C++ shell (main.mm, view_controller.mm, gl_view.mm)
# over the app core and the ARKit bridge. Generated as an Xcode project:
#   cmake -G Xcode -S . -B build/ios -DCMAKE_SYSTEM_NAME=iOS \
#     -DPOSABLE_IOS_TEAM=<Apple team id> [-DPOSABLE_IOS_BUNDLE_ID=org.posable.app]
# (README.md, "iOS"). ARKit's world tracking needs an A9 or later, so arm64 only.
set(POSABLE_IOS_BUNDLE_ID "org.posable.app" CACHE STRING "The app's bundle identifier")
set(POSABLE_IOS_TEAM "" CACHE STRING "The Apple development team that signs the app")
set(POSABLE_IOS_DEPLOYMENT_TARGET "14.0" CACHE STRING
  "Oldest iOS the app runs on (14: UIDocumentPickerViewController with content types)")

add_executable(posable MACOSX_BUNDLE main.mm view_controller.mm gl_view.mm)
target_link_libraries(posable PRIVATE posable::app posable::mobile posable::ar_arkit
  posable_warnings "-framework UIKit" "-framework QuartzCore" "-framework OpenGLES"
  "-framework ARKit" "-framework CoreVideo" "-framework UniformTypeIdentifiers")
target_compile_options(posable PRIVATE -fobjc-arc)
# GL headers of iOS's own for the shell; the core loads its entry points at run time.
target_compile_definitions(posable PRIVATE GLES_SILENCE_DEPRECATION)
set_target_properties(posable PROPERTIES
  OUTPUT_NAME Posable
  MACOSX_BUNDLE_INFO_PLIST ${CMAKE_CURRENT_SOURCE_DIR}/Info.plist.in
  MACOSX_BUNDLE_GUI_IDENTIFIER ${POSABLE_IOS_BUNDLE_ID}
  MACOSX_BUNDLE_BUNDLE_VERSION ${PROJECT_VERSION}
  MACOSX_BUNDLE_SHORT_VERSION_STRING ${PROJECT_VERSION}
  XCODE_ATTRIBUTE_PRODUCT_BUNDLE_IDENTIFIER ${POSABLE_IOS_BUNDLE_ID}
  XCODE_ATTRIBUTE_IPHONEOS_DEPLOYMENT_TARGET ${POSABLE_IOS_DEPLOYMENT_TARGET}
  XCODE_ATTRIBUTE_TARGETED_DEVICE_FAMILY "1,2"
  XCODE_ATTRIBUTE_ARCHS arm64
  XCODE_ATTRIBUTE_CLANG_ENABLE_OBJC_ARC YES
  XCODE_ATTRIBUTE_CODE_SIGN_STYLE Automatic
  XCODE_ATTRIBUTE_DEVELOPMENT_TEAM "${POSABLE_IOS_TEAM}")

# The bundled models and font, as the folder assets/ in the bundle (the core's Host::asset_dir).
# The recorded sessions are the desktop simulator's only.
add_custom_command(TARGET posable POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/assets/models
    $<TARGET_BUNDLE_DIR:posable>/assets/models
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/assets/fonts
    $<TARGET_BUNDLE_DIR:posable>/assets/fonts
  COMMENT "Bundling the sample models and the font")
