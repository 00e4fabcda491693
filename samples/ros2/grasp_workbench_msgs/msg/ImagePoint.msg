# A point of an image (pixels, origin top-left, x right, y down).
float64 x_px
float64 y_px
