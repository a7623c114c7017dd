"""The built-in QP/LP back-ends: one module each, registered through ``schemelab_register_backends``."""
