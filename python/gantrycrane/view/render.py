"""Pictures of a Scene with matplotlib (Agg, headless; no VTK): the frame with its deflection
exaggerated by `scale` over the undeformed frame (dashed), the rails, the trolley, the cable,
the payload and its path so far, the time. The trolley, cable and payload hang from the drawn
(exaggerated) beam: they are shifted by (scale - 1) times the beam's displacement at the
trolley, so the cable keeps its true length and angle.

- `still(scene, path, scale)`: one PNG (default: at the largest deflection, Scene.largest);
- `video(scene, path, scale, indices, fps)`: an MP4 through imageio-ffmpeg's ffmpeg, or a GIF
  through Pillow if that is missing (the path's suffix is changed to .gif).
"""

import math
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

SIZE, DPI = (8.0, 6.0), 100  # 800 x 600 pixels


def default_scale(scene, fraction=0.05):
    """The exaggeration that shows the largest |u| as `fraction` of the span, rounded down to
    1, 2 or 5 times a power of ten (at least 1)."""
    peak = float(np.linalg.norm(scene.u, axis=2).max()) if scene.deformed else 0.0
    if peak <= 0:
        return 1.0
    raw = fraction * scene.L / peak
    if raw <= 1:
        return 1.0
    decade = 10 ** math.floor(math.log10(raw))
    return max(m * decade for m in (1, 2, 5) if m * decade <= raw)


class Picture:
    """A figure of the scene whose artists `show(i)` moves to recorded time i."""

    def __init__(self, scene, scale):
        self.scene, self.scale = scene, scale
        self.base = scene.stations()
        self.u_trolley = scene.trolley_u()
        shift = (scale - 1) * self.u_trolley
        self.trolley = scene.trolley() + shift
        self.payload = scene.payload + shift
        self.fig = plt.figure(figsize=SIZE, dpi=DPI)
        ax = self.ax = self.fig.add_subplot(projection="3d")
        L, H = scene.L, scene.H
        ys = np.concatenate([scene.gantry_y, self.payload[:, 1]])
        mid, half = (ys.min() + ys.max()) / 2, max((ys.max() - ys.min()) / 2 + 1.0, 3.0)
        y0, y1 = mid - half, mid + half
        ax.set_xlim(-1.0, L + 1.0)
        ax.set_ylim(y0, y1)
        ax.set_zlim(0.0, H + 1.0)
        ax.set_box_aspect((L + 2.0, y1 - y0, H + 1.0), zoom=1.1)
        self.fig.subplots_adjust(left=0, right=1, bottom=0, top=1)
        ax.view_init(elev=18, azim=-58)
        ax.set_xlabel("X [m]")
        ax.set_ylabel("Y [m]")
        ax.set_zlabel("Z [m]")
        for x in (0.0, L):
            ax.plot([x, x], [y0, y1], [0, 0], color="0.55", lw=1.5)
        (self.undeformed,) = ax.plot([], [], [], color="0.6", lw=1, ls="--")
        (self.frame,) = ax.plot([], [], [], color="tab:blue", lw=2.5)
        (self.path,) = ax.plot([], [], [], color="tab:orange", lw=1, alpha=0.7)
        (self.cable,) = ax.plot([], [], [], color="0.2", lw=1)
        (self.cart,) = ax.plot([], [], [], "s", color="tab:green", ms=7)
        (self.load,) = ax.plot([], [], [], "o", color="tab:red", ms=9)
        note = "deflection x %g" % scale if scene.deformed else "frame undeformed (not recorded)"
        self.fig.text(0.5, 0.95, f"GantryCrane: {note}", ha="center", fontsize=13)
        self.label = self.fig.text(0.5, 0.91, "", ha="center", family="monospace")

    def show(self, i):
        s = self.scene
        b, u = self.base[i], s.u[i]
        self.undeformed.set_data_3d(b[:, 0], b[:, 1], b[:, 2])
        d = b + self.scale * u
        self.frame.set_data_3d(d[:, 0], d[:, 1], d[:, 2])
        p, c = self.payload, self.trolley[i]
        self.path.set_data_3d(p[: i + 1, 0], p[: i + 1, 1], p[: i + 1, 2])
        self.cable.set_data_3d([c[0], p[i, 0]], [c[1], p[i, 1]], [c[2], p[i, 2]])
        self.cart.set_data_3d([c[0]], [c[1]], [c[2]])
        self.load.set_data_3d([p[i, 0]], [p[i, 1]], [p[i, 2]])
        peak = np.linalg.norm(u, axis=1).max() * 1e3
        self.label.set_text(f"t = {s.t[i]:6.2f} s   max |u| = {peak:5.2f} mm")

    def pixels(self):
        self.fig.canvas.draw()
        return np.asarray(self.fig.canvas.buffer_rgba())[:, :, :3].copy()

    def close(self):
        plt.close(self.fig)


def still(scene, path, scale, index=None):
    """A PNG of recorded time `index` (default: the largest deflection); returns the path."""
    pic = Picture(scene, scale)
    try:
        pic.show(scene.largest() if index is None else index)
        pic.fig.savefig(path, dpi=DPI)
    finally:
        pic.close()
    return pathlib.Path(path)


def video(scene, path, scale, indices, fps):
    """An MP4 (H.264 through imageio-ffmpeg) of the recorded times `indices` at `fps` frames
    per second, or a GIF (Pillow) beside it when no ffmpeg is available; returns its path."""
    path = pathlib.Path(path)
    pic = Picture(scene, scale)
    try:
        try:
            import imageio.v2 as imageio
            import imageio_ffmpeg

            imageio_ffmpeg.get_ffmpeg_exe()
        except (ImportError, RuntimeError):
            return _gif(pic, path.with_suffix(".gif"), indices, fps)
        with imageio.get_writer(path, fps=fps, codec="libx264", quality=7,
                                macro_block_size=8, ffmpeg_log_level="error") as w:
            for i in indices:
                pic.show(i)
                w.append_data(pic.pixels())
        return path
    finally:
        pic.close()


def _gif(pic, path, indices, fps):
    from PIL import Image

    frames = []
    for i in indices:
        pic.show(i)
        frames.append(Image.fromarray(pic.pixels()).quantize(colors=64))
    frames[0].save(path, save_all=True, append_images=frames[1:],
                   duration=max(20, int(round(1000 / fps))), loop=0)
    return path
