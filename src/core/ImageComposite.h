#pragma once
// Compositing premultiplied float RGBA images (core/Image.h): the operator that joins the
// images of disjoint parts of a volume drawn one at a time (bricks, and later ranks), in
// visibility order. For premultiplied colour, `front over behind` is
//   out = front + (1 − α_front)·behind     (Porter & Duff 1984)
// per channel, alpha included; it is associative, so compositing the parts front to back
// or back to front gives the same image up to float rounding. GL-free.
#include "core/Image.h"

namespace ptvr {

// `acc` lies in front of `behind` (front-to-back compositing): acc ← acc + (1 − α_acc)·behind,
// within `rect` (pixels outside it keep acc: `behind` is empty there). Same sizes, or Error.
void compositeBehind(ImageRGBA& acc, const ImageRGBA& behind, PixelRect rect);

// True when every pixel of `rect` in `acc` has alpha of at least `alpha`: every ray through
// the rect is already that opaque, so what lies behind adds at most 1 − alpha to any pixel.
bool allOpaque(const ImageRGBA& acc, PixelRect rect, float alpha);

}  // namespace ptvr
