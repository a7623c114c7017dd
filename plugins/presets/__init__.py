"""The built-in scheme presets: one module each, registered through ``schemelab_register_presets``."""
