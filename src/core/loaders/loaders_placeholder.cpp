// Replaced by the glTF and light-file loaders.
