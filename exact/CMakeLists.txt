# regrasp::exact — exact and certified decisions (MODEL §8). Not built yet: it is issue 3.
# The folder exists so that the layout and the build's add_subdirectory are in place.
