# plot: pictures that explain motion — top-down and angular-speed plots
# (PNG/SVG), the Slerp-vs-Squad composed frames and strips, text rasterising
# (our own, on FreeType).
pathcast_module(pathcast_plot DEPS pathcast_base pathcast_path pathcast_output pathcast_image
  Freetype::Freetype fmt::fmt)
