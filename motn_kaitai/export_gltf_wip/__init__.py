"""glTF export and rig files, developed here until the export package exists (issue 23);
the modules move to ``motn_kaitai/export/`` unchanged."""
