// Decoding of the report's data: large arrays come as base64 of little-endian Float32 (or bytes).

export function decodeBytes(base64) {
  if (!base64) return new Uint8Array(0);
  if (typeof Uint8Array.fromBase64 === 'function') return Uint8Array.fromBase64(base64);
  const text = atob(base64);
  const bytes = new Uint8Array(text.length);
  for (let i = 0; i < text.length; ++i) bytes[i] = text.charCodeAt(i);
  return bytes;
}

export function decodeFloats(base64) {
  const bytes = decodeBytes(base64);
  return new Float32Array(bytes.buffer, bytes.byteOffset, bytes.byteLength / 4);
}

// A distinct colour for item i of n (golden-angle hues).
export function colour(i, saturation = 70, lightness = 55) {
  return `hsl(${(i * 137.508) % 360}, ${saturation}%, ${lightness}%)`;
}

export function element(tag, attributes = {}, ...children) {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(attributes)) {
    if (key === 'class') node.className = value;
    else if (key === 'text') node.textContent = value;
    else node.setAttribute(key, value);
  }
  for (const child of children) node.append(child);
  return node;
}
