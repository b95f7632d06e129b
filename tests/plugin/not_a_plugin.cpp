// A shared library without the plugin entry points.
extern "C" __attribute__((visibility("default"))) int pedilab_not_a_plugin() { return 1; }
