# lfmview (window, input, overlay, --benchmark) arrives with the viewer issue; it will link
# renderer and lfmformat only.
