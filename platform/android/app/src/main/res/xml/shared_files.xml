<?xml version="1.0" encoding="utf-8"?>
<!-- What FileProvider may hand out: the exports folder in the app's files (PhoneFolders). -->
<paths>
    <files-path name="exports" path="exports/" />
</paths>
