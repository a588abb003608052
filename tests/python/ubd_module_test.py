"""The Python module (engine/bindings/python) with the system Python: the toolbox's detections on
test640x480, orientations on the Penn-Fudan sample, frames read in place through any row stride,
and ubd.Error with the engine's message for every frame the engine cannot take.
Usage: ubd_module_test.py TESTS_DIR MODELS_DIR (ctest passes both, PYTHONPATH holds the module)."""
import sys
import threading
import unittest

import numpy as np

import ubd

TESTS, MODELS = sys.argv[1], sys.argv[2]


def read_ppm(path):
    with open(path, "rb") as f:
        data = f.read()
    fields = data.split(maxsplit=4)
    assert fields[0] == b"P6" and fields[3] == b"255"
    w, h = int(fields[1]), int(fields[2])
    return np.frombuffer(fields[4][: w * h * 3], dtype=np.uint8).reshape(h, w, 3)


def iou(a, b):
    x0, y0 = max(a[0], b[0]), max(a[1], b[1])
    x1, y1 = min(a[0] + a[2], b[0] + b[2]), min(a[1] + a[3], b[1] + b[3])
    inter = max(0.0, x1 - x0) * max(0.0, y1 - y0)
    return inter / (a[2] * a[3] + b[2] * b[3] - inter)


class ModuleTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.golden = read_ppm(TESTS + "/golden/test640x480.ppm")
        cls.sample = read_ppm(TESTS + "/golden/pennfudan_FudanPed00047.ppm")
        cls.det = ubd.Detector(MODELS + "/acfinria.ubm", pose_model=MODELS + "/pose.ubm", max_width=640, max_height=640)

    def test_toolbox_detections(self):
        ref = np.loadtxt(TESTS + "/golden/detections_640x480.txt", dtype=np.float64)
        det = ubd.Detector(MODELS + "/acfinria.ubm")
        self.assertFalse(det.has_pose)
        r = det.detect(self.golden)
        self.assertEqual(len(r), len(ref))
        self.assertEqual(r.boxes.shape, (len(ref), 4))
        self.assertEqual(r.boxes.dtype, np.float32)
        for box, score, want in zip(r.boxes, r.scores, ref):
            self.assertGreater(iou(box, want[:4]), 0.999)
            self.assertAlmostEqual(float(score), want[4], delta=1e-3 * abs(want[4]) + 1e-4)
        self.assertEqual(r.poses, ["?"] * len(ref))
        self.assertTrue((r.pose_ids == -1).all())

    def test_poses_on_sample(self):
        r = self.det.detect(self.sample)
        self.assertGreaterEqual(len(r), 1)
        self.assertTrue(all(p in ubd.POSES for p in r.poses))
        self.assertTrue((np.argmax(r.pose_scores, axis=1) == r.pose_ids).all())
        self.assertTrue((np.diff(r.scores) <= 0).all())
        self.assertGreater(r.detect_ms, 0)
        for p, b, s in zip(r.poses, r.boxes, r.scores):
            print("sample: %s %.1f" % (np.round(b, 1).tolist(), s), p)

    def test_strided_views_are_read_in_place(self):
        full = self.det.detect(self.sample)
        # A frame inside a larger buffer (row stride > row): a crop view, and padded rows.
        padded = np.zeros((self.sample.shape[0] + 20, self.sample.shape[1] + 30, 3), np.uint8)
        padded[7 : 7 + self.sample.shape[0], 11 : 11 + self.sample.shape[1]] = self.sample
        view = padded[7 : 7 + self.sample.shape[0], 11 : 11 + self.sample.shape[1]]
        self.assertFalse(view.flags.c_contiguous)
        r = self.det.detect(view)
        np.testing.assert_array_equal(r.boxes, full.boxes)
        np.testing.assert_array_equal(r.scores, full.scores)
        self.assertEqual(r.poses, full.poses)
        # Read-only memory (e.g. a frame of a bytes object) is fine: nothing is written or copied.
        ro = np.frombuffer(self.sample.tobytes(), np.uint8).reshape(self.sample.shape)
        self.assertFalse(ro.flags.writeable)
        np.testing.assert_array_equal(self.det.detect(ro).boxes, full.boxes)
        # BGR (OpenCV's order) with format="bgr".
        bgr = np.ascontiguousarray(self.sample[:, :, ::-1])
        np.testing.assert_array_equal(self.det.detect(bgr, format="bgr").boxes, full.boxes)

    def test_bad_frames_raise_engine_messages(self):
        cases = [
            (self.sample.astype(np.float32), "not uint8", ubd.Error),
            (self.sample[:, :, 0], "shape must be", ubd.Error),
            (np.zeros((10, 10, 4), np.uint8), "shape must be", ubd.Error),
            (self.sample[:, ::2], "must be packed", ubd.Error),
            (self.sample[:, :, ::-1], "must be packed", ubd.Error),
            (self.sample[::-1], "negative row stride", ubd.Error),
            (np.zeros((20, 20, 3), np.uint8), "smaller than the model window", ubd.Error),
            (np.zeros((0, 20, 3), np.uint8), "width and height must be positive", ubd.Error),
        ]
        for frame, text, kind in cases:
            with self.assertRaises(kind) as ctx:
                self.det.detect(frame)
            self.assertIn(text, str(ctx.exception))
            self.assertIsInstance(ctx.exception.status, int)
        with self.assertRaisesRegex(ubd.Error, "pixel format not supported"):
            self.det.detect(self.sample, format="yuv")
        with self.assertRaisesRegex(TypeError, "incompatible function arguments"):
            self.det.detect([[1, 2, 3]])
        with self.assertRaisesRegex(ubd.Error, "cannot be opened|No such file"):
            ubd.Detector(MODELS + "/missing.ubm")
        with self.assertRaisesRegex(ubd.Error, "not a detector model"):
            ubd.Detector(MODELS + "/pose.ubm")
        with self.assertRaisesRegex(ubd.Error, "not a pose model"):
            ubd.Detector(MODELS + "/acfinria.ubm", pose_model=MODELS + "/acfinria.ubm")
        with self.assertRaisesRegex(ubd.Error, "isa 'mmx'"):
            ubd.Detector(MODELS + "/acfinria.ubm", isa="mmx")
        # The detector still works after all that.
        self.assertGreaterEqual(len(self.det.detect(self.sample)), 1)

    def test_larger_frame_resizes_once(self):
        det = ubd.Detector(MODELS + "/acfinria.ubm", max_width=320, max_height=240)
        r = det.detect(self.golden)
        self.assertEqual((det.max_width, det.max_height), (640, 480))
        self.assertEqual(len(r), 4)

    def test_threads_share_one_detector(self):
        want = self.det.detect(self.sample).boxes
        results = []

        def work():
            for _ in range(3):
                results.append(self.det.detect(self.sample).boxes)

        threads = [threading.Thread(target=work) for _ in range(2)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        self.assertEqual(len(results), 6)
        for b in results:
            np.testing.assert_array_equal(b, want)


if __name__ == "__main__":
    print("python", sys.version.split()[0], "numpy", np.__version__, "ubd", ubd.__version__, "isa", ubd.active_isa())
    unittest.main(argv=sys.argv[:1], verbosity=2)
