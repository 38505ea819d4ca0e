# image: pathcast's images without an image library — the Raster type, our
# PNG encoder (libdeflate), and the loader of the image module
# (renderer/image_oiio, docs/architecture.md#the-image-module) through which
# images are read and textures sampled.
pathcast_module(pathcast_image DEPS pathcast_base PkgConfig::libdeflate ${CMAKE_DL_LIBS})
