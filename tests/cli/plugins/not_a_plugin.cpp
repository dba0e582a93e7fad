// A shared module without the plug-in entry points.
extern "C" int some_other_function(void) { return 42; }
