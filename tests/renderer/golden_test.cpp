// (stub: being written) golden images
