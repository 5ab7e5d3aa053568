// A widget per uniform, by its type: a slider for a float (its range from a `// range A..B`
// comment, else around its default), a colour picker for a vec3 whose default is a colour
// (every component in [0, 1]) or whose name says colour, number fields for other vectors and
// ints, a checkbox for a bool (see isColour for which vec3s are colours). onChange(name, value) receives numbers (arrays for vectors).
function hex(rgb) {
  return '#' + rgb.map((c) => Math.round(Math.min(Math.max(c, 0), 1) * 255).toString(16).padStart(2, '0')).join('');
}

function fromHex(text) {
  return [1, 3, 5].map((i) => parseInt(text.slice(i, i + 2), 16) / 255);
}

// A vec3 is a colour when its name says so, or when its default lies in [0, 1] and its name
// does not say it is a place or a direction (Center = (0.5, 0.5, 0) is a position).
function isColour(u) {
  if (u.type !== 'vec3') return false;
  if (/colou?r/i.test(u.name)) return true;
  if (/cent(er|re)|offset|dir|scale|size|pos|axis|normal|light|freq/i.test(u.name)) return false;
  return u.default.every((c) => c >= 0 && c <= 1);
}

function sliderRange(u) {
  if (u.range) return u.range;
  const d = Number(u.default);
  if (d === 0) return [-1, 1];
  return d > 0 ? [0, 2 * d] : [2 * d, 0];
}

// Six significant digits: a float uniform's default arrives as the float it is (0.8999999762).
const shown = (v) => String(Number(Number(v).toPrecision(6)));

function numberField(value, step, onInput) {
  const input = document.createElement('input');
  input.type = 'number';
  input.step = step;
  input.value = shown(value);
  input.addEventListener('input', () => onInput(Number(input.value)));
  return input;
}

export function buildWidgets(form, uniforms, values, onChange) {
  form.replaceChildren();
  for (const u of uniforms) {
    if (u.convention) continue;  // set from the frame (Preview.frameValue), as its tool does
    const label = document.createElement('label');
    label.textContent = `${u.type} ${u.name}`;
    label.htmlFor = `u-${u.name}`;
    const cell = document.createElement('span');
    const value = values[u.name] ?? u.default;
    if (u.type === 'float') {
      const [lo, hi] = sliderRange(u);
      const slider = document.createElement('input');
      slider.type = 'range';
      slider.id = `u-${u.name}`;
      slider.dataset.uniform = u.name;
      slider.min = lo; slider.max = hi; slider.step = (hi - lo) / 1000;
      slider.value = value;
      const number = numberField(value, 'any', (v) => { slider.value = v; onChange(u.name, v); });
      slider.addEventListener('input', () => { number.value = shown(slider.value); onChange(u.name, Number(slider.value)); });
      cell.append(slider, number);
    } else if (isColour(u)) {
      const picker = document.createElement('input');
      picker.type = 'color';
      picker.id = `u-${u.name}`;
      picker.dataset.uniform = u.name;
      picker.value = hex(value);
      picker.addEventListener('input', () => onChange(u.name, fromHex(picker.value)));
      cell.append(picker);
    } else if (u.type === 'bool') {
      const box = document.createElement('input');
      box.type = 'checkbox';
      box.id = `u-${u.name}`;
      box.checked = Boolean(value);
      box.addEventListener('change', () => onChange(u.name, box.checked ? 1 : 0));
      cell.append(box);
    } else {
      const components = Array.isArray(value) ? [...value] : [value];
      const integer = u.type.startsWith('i') || u.type === 'int';
      components.forEach((c, i) => {
        const field = numberField(c, integer ? 1 : 'any', (v) => {
          components[i] = v;
          onChange(u.name, components.length === 1 ? components[0] : [...components]);
        });
        if (i === 0) field.id = `u-${u.name}`;
        cell.append(field);
      });
    }
    form.append(label, cell);
  }
}

// A row per sampler2D: the image bound to it, chosen from the served directory's images
// (`images`, paths under --root), and its wrap mode. onChange(name, path or '', wrap).
export function appendImageWidgets(form, samplers, images, bindings, onChange) {
  for (const name of samplers) {
    const label = document.createElement('label');
    label.textContent = `sampler2D ${name}`;
    label.htmlFor = `u-${name}`;
    const cell = document.createElement('span');
    const choice = document.createElement('select');
    choice.id = `u-${name}`;
    choice.dataset.sampler = name;
    choice.append(new Option('(no image)', ''));
    for (const path of images) choice.append(new Option(path, path));
    const wrap = document.createElement('select');
    wrap.dataset.wrap = name;
    for (const w of ['repeat', 'clamp', 'mirror']) wrap.append(new Option(w, w));
    const bound = bindings[name];
    if (bound) {
      if (!images.includes(bound.path)) choice.append(new Option(bound.path, bound.path));
      choice.value = bound.path;
      wrap.value = bound.wrap;
    }
    const changed = () => onChange(name, choice.value, wrap.value);
    choice.addEventListener('change', changed);
    wrap.addEventListener('change', changed);
    cell.append(choice, wrap);
    form.append(label, cell);
  }
}
