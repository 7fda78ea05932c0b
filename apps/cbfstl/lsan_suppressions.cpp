// LeakSanitizer's built-in suppressions for the cbfstl program (read only in sanitizer builds;
// an unused function otherwise). Fontconfig, which Cairo's text drawing uses to find the font,
// keeps pattern caches it never frees; that is fontconfig's, not a leak of ours, and without
// this every sanitized `--video` run would fail at exit.

extern "C" const char* __lsan_default_suppressions();  // NOLINT: the sanitizer's hook
extern "C" const char* __lsan_default_suppressions() { return "leak:libfontconfig.so\n"; }
