# CDash-style project settings (ctest -D Experimental submits here when a dashboard exists).
set(CTEST_PROJECT_NAME "urabench")
set(CTEST_NIGHTLY_START_TIME "01:00:00 UTC")
set(CTEST_SUBMIT_URL "https://my.cdash.org/submit.php?project=urabench")
set(CTEST_DROP_SITE_CDASH TRUE)
