// Image textures as proctex reads them (texture/image_texture.h): sRGB-decoded (SRGB8_ALPHA8),
// the image's bottom row at t = 0 (GL's convention), no colour management, mipmapped,
// LINEAR_MIPMAP_LINEAR, wrapped. `image` is a decoded HTMLImageElement (an ImageBitmap would
// ignore the unpack settings). The tests' harness page inlines this function (its source text),
// so the editor and the tests bind images alike. Leaves the new texture bound to the active unit.
export function uploadImageTexture(gl, image, wrap) {
  const wraps = { repeat: gl.REPEAT, clamp: gl.CLAMP_TO_EDGE, mirror: gl.MIRRORED_REPEAT };
  const texture = gl.createTexture();
  gl.bindTexture(gl.TEXTURE_2D, texture);
  gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, true);
  gl.pixelStorei(gl.UNPACK_COLORSPACE_CONVERSION_WEBGL, gl.NONE);
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.SRGB8_ALPHA8, gl.RGBA, gl.UNSIGNED_BYTE, image);
  gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, false);
  gl.generateMipmap(gl.TEXTURE_2D);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR_MIPMAP_LINEAR);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, wraps[wrap] ?? gl.REPEAT);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, wraps[wrap] ?? gl.REPEAT);
  return texture;
}
