package org.posable;

import android.Manifest;
import android.app.NativeActivity;
import android.content.Intent;
import android.content.pm.PackageManager;
import android.database.Cursor;
import android.net.Uri;
import android.os.ParcelFileDescriptor;
import android.provider.OpenableColumns;
import android.util.DisplayMetrics;
import android.view.View;
import android.widget.Toast;
import androidx.core.content.FileProvider;
import java.io.File;

/**
 * Posable's activity: the native code (libposable.so, platform/android/native) runs the app on
 * NativeActivity's glue thread. This class holds only what native code cannot do alone: the
 * permission dialog and its answer, the system's document picker and its result, the share sheet,
 * immersive full screen and toasts. The native side calls the public methods from its own thread
 * (they hop to the UI thread where Android asks for it) and registers the two native methods.
 */
public class PosableActivity extends NativeActivity {
    private static final int REQUEST_CAMERA = 1;
    private static final int REQUEST_MODEL = 2;

    /** The camera permission's answer. */
    private native void nativePermissionResult(boolean granted);

    /** A picked document, open for reading (fd, owned by the receiver; -1: unreadable). */
    private native void nativeModelPicked(int fd, String name);

    public boolean hasCameraPermission() {
        return checkSelfPermission(Manifest.permission.CAMERA) == PackageManager.PERMISSION_GRANTED;
    }

    public void requestCameraPermission() {
        runOnUiThread(() -> requestPermissions(new String[] {Manifest.permission.CAMERA},
                REQUEST_CAMERA));
    }

    @Override
    public void onRequestPermissionsResult(int code, String[] permissions, int[] results) {
        super.onRequestPermissionsResult(code, permissions, results);
        if (code == REQUEST_CAMERA) {
            nativePermissionResult(
                    results.length > 0 && results[0] == PackageManager.PERMISSION_GRANTED);
        }
    }

    /** The Storage Access Framework's picker, for any file: model types are rarely registered. */
    public void pickModel() {
        runOnUiThread(() -> {
            Intent intent = new Intent(Intent.ACTION_OPEN_DOCUMENT);
            intent.addCategory(Intent.CATEGORY_OPENABLE);
            intent.setType("*/*");
            startActivityForResult(intent, REQUEST_MODEL);
        });
    }

    @Override
    protected void onActivityResult(int code, int result, Intent data) {
        super.onActivityResult(code, result, data);
        if (code != REQUEST_MODEL || result != RESULT_OK || data == null || data.getData() == null) {
            return;
        }
        Uri uri = data.getData();
        String name = displayName(uri);
        int fd = -1;
        try {
            ParcelFileDescriptor file = getContentResolver().openFileDescriptor(uri, "r");
            if (file != null) fd = file.detachFd();
        } catch (Exception e) {
            fd = -1;
        }
        nativeModelPicked(fd, name);
    }

    private String displayName(Uri uri) {
        try (Cursor cursor = getContentResolver().query(
                     uri, new String[] {OpenableColumns.DISPLAY_NAME}, null, null, null)) {
            if (cursor != null && cursor.moveToFirst() && !cursor.isNull(0)) {
                return cursor.getString(0);
            }
        } catch (Exception e) {
            // The name is only a hint; the native side names the copy "model" without one.
        }
        String last = uri.getLastPathSegment();
        return last != null ? last : "";
    }

    /** The share sheet for a file in the exports folder (res/xml/shared_files.xml). */
    public void share(String path, String mimeType) {
        runOnUiThread(() -> {
            try {
                Uri uri = FileProvider.getUriForFile(
                        this, getPackageName() + ".files", new File(path));
                Intent send = new Intent(Intent.ACTION_SEND);
                send.setType(mimeType);
                send.putExtra(Intent.EXTRA_STREAM, uri);
                send.addFlags(Intent.FLAG_GRANT_READ_URI_PERMISSION);
                startActivity(Intent.createChooser(send, null));
            } catch (Exception e) {
                Toast.makeText(this, "Cannot share " + path + ": " + e.getMessage(),
                        Toast.LENGTH_LONG).show();
            }
        });
    }

    /** Immersive full screen, again at each focus gain as Android asks. */
    public void hideSystemBars() {
        runOnUiThread(() -> getWindow().getDecorView().setSystemUiVisibility(
                View.SYSTEM_UI_FLAG_IMMERSIVE_STICKY | View.SYSTEM_UI_FLAG_FULLSCREEN
                | View.SYSTEM_UI_FLAG_HIDE_NAVIGATION | View.SYSTEM_UI_FLAG_LAYOUT_STABLE
                | View.SYSTEM_UI_FLAG_LAYOUT_HIDE_NAVIGATION
                | View.SYSTEM_UI_FLAG_LAYOUT_FULLSCREEN));
    }

    public void showMessage(String text) {
        runOnUiThread(() -> Toast.makeText(this, text, Toast.LENGTH_LONG).show());
    }

    /** android.view.Surface.ROTATION_0..270 as 0..3. */
    @SuppressWarnings("deprecation")
    public int displayRotation() {
        return getWindowManager().getDefaultDisplay().getRotation();
    }

    /** xdpi, ydpi, densityDpi and the factory density, for pixels per millimetre. */
    public float[] displayDensity() {
        DisplayMetrics m = getResources().getDisplayMetrics();
        return new float[] {m.xdpi, m.ydpi, m.densityDpi, DisplayMetrics.DENSITY_DEVICE_STABLE};
    }

    /** Changes with every install or update: the bundled assets are copied out again then. */
    public String apkStamp() {
        File apk = new File(getPackageCodePath());
        return apk.length() + "-" + apk.lastModified();
    }
}
