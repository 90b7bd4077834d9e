<?xml version="1.0" encoding="utf-8"?>
<!-- Posable for Android. AR is optional: the app poses models over a still backdrop where ARCore
     is missing, declined, or the camera is refused, and asks for them at run time. -->
<manifest xmlns:android="http://schemas.android.com/apk/res/android">

    <uses-permission android:name="android.permission.CAMERA" />
    <!-- Not required, so that devices without ARCore or a camera can install the app too. -->
    <uses-feature android:name="android.hardware.camera" android:required="false" />
    <uses-feature android:name="android.hardware.camera.ar" android:required="false" />
    <uses-feature android:glEsVersion="0x00030000" android:required="true" />

    <application
        android:allowBackup="false"
        android:hasCode="true"
        android:label="Posable"
        android:theme="@android:style/Theme.NoTitleBar.Fullscreen">

        <!-- ARCore: optional (installed on demand through the Play Store). -->
        <meta-data android:name="com.google.ar.core" android:value="optional" />

        <!-- The activity handles every configuration change itself (the glue reports it), so
             that turning the phone does not recreate it and the GL context. -->
        <activity
            android:name=".PosableActivity"
            android:configChanges="orientation|screenSize|screenLayout|smallestScreenSize|density|keyboard|keyboardHidden|navigation|uiMode"
            android:exported="true"
            android:launchMode="singleTask"
            android:screenOrientation="fullUser">
            <meta-data android:name="android.app.lib_name" android:value="posable" />
            <intent-filter>
                <action android:name="android.intent.action.MAIN" />
                <category android:name="android.intent.category.LAUNCHER" />
            </intent-filter>
        </activity>

        <!-- Exports handed to other apps through the share sheet. -->
        <provider
            android:name="androidx.core.content.FileProvider"
            android:authorities="${applicationId}.files"
            android:exported="false"
            android:grantUriPermissions="true">
            <meta-data
                android:name="android.support.FILE_PROVIDER_PATHS"
                android:resource="@xml/shared_files" />
        </provider>
    </application>
</manifest>
