// The camera images the run took (images.jsonl): per camera, the last one at or before the
// cursor, and a strip of all of them that seeks to an image's time.
export class ImagePanel {
  constructor(container, strip, images, { onSeek }) {
    this.images = images;
    this.cameras = [...new Set(images.map((i) => i.camera))];
    container.innerHTML = '';
    strip.innerHTML = '';
    this.views = new Map();
    for (const cam of this.cameras) {
      const fig = document.createElement('figure');
      fig.className = 'camera';
      fig.dataset.camera = cam;
      const img = document.createElement('img');
      img.alt = cam;
      const cap = document.createElement('figcaption');
      fig.append(img, cap);
      container.appendChild(fig);
      this.views.set(cam, { img, cap, shown: null });
    }
    if (!images.length) container.textContent = 'This run took no camera images.';
    images.forEach((im) => {
      const b = document.createElement('button');
      b.type = 'button';
      b.className = 'thumb';
      b.title = `${im.t_s.toFixed(2)} s · ${im.camera} · ${im.stage}`;
      b.textContent = `${im.t_s.toFixed(1)}`;
      b.onclick = () => onSeek(im.t_s);
      strip.appendChild(b);
      im.button = b;
    });
  }

  setTime(t) {
    for (const [cam, v] of this.views) {
      let last = null;
      for (const im of this.images) if (im.camera === cam && im.t_s <= t + 1e-9) last = im;
      if (last === v.shown) continue;
      v.shown = last;
      v.img.hidden = !last;
      if (last) v.img.src = `run/${last.file}`;
      v.cap.textContent = last ? `${cam} · ${last.t_s.toFixed(2)} s · ${last.stage}` : `${cam}: no image yet`;
    }
    for (const im of this.images)
      im.button.classList.toggle('shown', [...this.views.values()].some((v) => v.shown === im));
  }
}
