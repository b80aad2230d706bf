# Fitting the vertex light fields: visibility (Embree), surface resampling, view interpolation
# (CGAL's 2D Delaunay triangulation), PCA / NMF factorisation (Eigen), per-vertex term selection,
# the unseen-vertex fill and the assembly of the maps.
add_library(lfm_fit STATIC
  conversion_mesh.cpp
  factor_nmf.cpp
  factor_pca.cpp
  light_field.cpp
  map_assembly.cpp
  map_precision.cpp
  randomized_svd.cpp
  resample.cpp
  surface_resolution.cpp
  term_allocation.cpp
  unseen_vertices.cpp
  vertex_fit.cpp
  vertex_fit_codec.cpp
  view_interpolation.cpp
  visibility.cpp
)
target_include_directories(lfm_fit PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lfm_fit PUBLIC lfm_capture Eigen3::Eigen lfm_warnings PRIVATE lfm_raytrace CGAL::CGAL)
