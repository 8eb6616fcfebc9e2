#!/usr/bin/python3
"""The reference FPN (MonoDepth-FPN-PyTorch's I2D, as the paper's code uses it) in PyTorch, and
tools around it for tofmpi:

  tofmpi-fpn.py to-torchscript CHECKPOINT.pth OUT.pt [--backbone 101] [--width 640 --height 480]
      turns a reference-code checkpoint (a state dict of I2D, or a dict holding one under
      'model' / 'state_dict') into a TorchScript file that `tofmpi predict --model OUT.pt`
      and the studio load. The module names are the reference's (layer0..4, toplayer,
      latlayer1-3, smooth1-3, agg1-4, up1-3, predict1-2), so its state dict loads as it is.

  tofmpi-fpn.py parity DIR [--backbone 18] [--seed 1] [--width 96 --height 64] [--input depth+ab]
      writes a randomly initialized model as TorchScript (DIR/model.pt) and as a state dict
      (DIR/state_dict.pth), an input (DIR/input.f32) and the model's output (DIR/output.f32,
      eval mode), for tofmpi's C++ parity test. With --input depth or depth+ab the input is
      made by make_input from a random depth (DIR/depth.f32, mm) and AB (DIR/ab.f32), as
      tofmpi makes a model's input from a frame.

Needs Debian's python3-torch (no torchvision: the ResNet is built here with torchvision's
parameter names). The output is the reference's: Sigmoid, then bilinear x4 (align_corners
False); inputs are padded by the caller (tofmpi pads to a multiple of 32 and crops back).
"""

import argparse
import json
import os
import sys

try:
    import torch
    import torch.nn as nn
    import torch.nn.functional as F
except ImportError:  # --help (and the man page made from it) work without PyTorch
    torch = None

    class nn:  # noqa: N801 - the classes below are defined, not usable, without PyTorch
        Module = object


class BasicBlock(nn.Module):
    expansion = 1

    def __init__(self, inplanes, planes, stride=1):
        super().__init__()
        self.conv1 = nn.Conv2d(inplanes, planes, 3, stride, 1, bias=False)
        self.bn1 = nn.BatchNorm2d(planes)
        self.conv2 = nn.Conv2d(planes, planes, 3, 1, 1, bias=False)
        self.bn2 = nn.BatchNorm2d(planes)
        self.downsample = None
        if stride != 1 or inplanes != planes:
            self.downsample = nn.Sequential(nn.Conv2d(inplanes, planes, 1, stride, bias=False), nn.BatchNorm2d(planes))

    def forward(self, x):
        y = F.relu(self.bn1(self.conv1(x)))
        y = self.bn2(self.conv2(y))
        return F.relu(y + (self.downsample(x) if self.downsample is not None else x))


class Bottleneck(nn.Module):
    expansion = 4

    def __init__(self, inplanes, planes, stride=1):
        super().__init__()
        out = planes * 4
        self.conv1 = nn.Conv2d(inplanes, planes, 1, bias=False)
        self.bn1 = nn.BatchNorm2d(planes)
        self.conv2 = nn.Conv2d(planes, planes, 3, stride, 1, bias=False)
        self.bn2 = nn.BatchNorm2d(planes)
        self.conv3 = nn.Conv2d(planes, out, 1, bias=False)
        self.bn3 = nn.BatchNorm2d(out)
        self.downsample = None
        if stride != 1 or inplanes != out:
            self.downsample = nn.Sequential(nn.Conv2d(inplanes, out, 1, stride, bias=False), nn.BatchNorm2d(out))

    def forward(self, x):
        y = F.relu(self.bn1(self.conv1(x)))
        y = F.relu(self.bn2(self.conv2(y)))
        y = self.bn3(self.conv3(y))
        return F.relu(y + (self.downsample(x) if self.downsample is not None else x))


LAYOUTS = {18: (BasicBlock, [2, 2, 2, 2]), 34: (BasicBlock, [3, 4, 6, 3]),
           50: (Bottleneck, [3, 4, 6, 3]), 101: (Bottleneck, [3, 4, 23, 3])}


def stage(block, inplanes, planes, blocks, stride):
    layers = [block(inplanes, planes, stride)]
    inplanes = planes * block.expansion
    layers += [block(inplanes, planes) for _ in range(1, blocks)]
    return nn.Sequential(*layers), inplanes


def agg_node(cin, cout):
    return nn.Sequential(nn.Conv2d(cin, cin, 3, 1, 1), nn.ReLU(), nn.Conv2d(cin, cout, 3, 1, 1), nn.ReLU())


def upshuffle(cin, cout, r):
    return nn.Sequential(nn.Conv2d(cin, cout * r * r, 3, 1, 1), nn.PixelShuffle(r), nn.ReLU())


class I2D(nn.Module):
    def __init__(self, backbone=101):
        super().__init__()
        block, blocks = LAYOUTS[backbone]
        self.layer0 = nn.Sequential(nn.Conv2d(3, 64, 7, 2, 3, bias=False), nn.BatchNorm2d(64), nn.ReLU(),
                                    nn.MaxPool2d(3, 2, 1))
        c = 64
        s1, c = stage(block, c, 64, blocks[0], 1)
        c2 = c
        s2, c = stage(block, c, 128, blocks[1], 2)
        c3 = c
        s3, c = stage(block, c, 256, blocks[2], 2)
        c4 = c
        s4, c = stage(block, c, 512, blocks[3], 2)
        self.layer1, self.layer2 = nn.Sequential(s1), nn.Sequential(s2)
        self.layer3, self.layer4 = nn.Sequential(s3), nn.Sequential(s4)
        self.toplayer = nn.Conv2d(c, 256, 1)
        self.latlayer1 = nn.Conv2d(c4, 256, 1)
        self.latlayer2 = nn.Conv2d(c3, 256, 1)
        self.latlayer3 = nn.Conv2d(c2, 256, 1)
        self.smooth1 = nn.Conv2d(256, 256, 3, 1, 1)
        self.smooth2 = nn.Conv2d(256, 256, 3, 1, 1)
        self.smooth3 = nn.Conv2d(256, 256, 3, 1, 1)
        self.agg1, self.agg2, self.agg3, self.agg4 = (agg_node(256, 128) for _ in range(4))
        self.up1, self.up2, self.up3 = upshuffle(128, 128, 8), upshuffle(128, 128, 4), upshuffle(128, 128, 2)
        self.predict1 = nn.Sequential(nn.Conv2d(512, 128, 3, 1, 1), nn.ReLU())
        self.predict2 = nn.Sequential(nn.Conv2d(128, 1, 3, 1, 1), nn.Sigmoid())

    @staticmethod
    def _upsample_add(x, y):
        return F.interpolate(x, size=y.shape[2:], mode="bilinear", align_corners=False) + y

    def forward(self, x):
        c1 = self.layer0(x)
        c2 = self.layer1(c1)
        c3 = self.layer2(c2)
        c4 = self.layer3(c3)
        c5 = self.layer4(c4)
        p5 = self.toplayer(c5)
        p4 = self.smooth1(self._upsample_add(p5, self.latlayer1(c4)))
        p3 = self.smooth2(self._upsample_add(p4, self.latlayer2(c3)))
        p2 = self.smooth3(self._upsample_add(p3, self.latlayer3(c2)))
        d5, d4, d3, d2 = self.up1(self.agg1(p5)), self.up2(self.agg2(p4)), self.up3(self.agg3(p3)), self.agg4(p2)
        size = d2.shape[2:]
        vol = torch.cat([F.interpolate(d, size=size, mode="bilinear", align_corners=False) for d in (d5, d4, d3)]
                        + [d2], dim=1)
        out = self.predict2(self.predict1(vol))
        return F.interpolate(out, scale_factor=4, mode="bilinear", align_corners=False)


def make_input(depth, ab=None):
    """A model's input from a depth image (H x W tensor, mm, 0 = invalid), as tofmpi builds it
    (core/model/inference.h): depth / its maximum in three channels; with `ab` (a depth+ab
    model) channel 2 is min(1, AB d^2 / q99), d the normalized depth and q99 the 99th
    percentile of AB d^2 over the pixels with valid depth and AB > 0, 0 elsewhere."""
    depth = torch.where(torch.isfinite(depth) & (depth > 0), depth, torch.zeros_like(depth)).float()
    d = depth / depth.max()
    channels = [d, d, d]
    if ab is not None:
        ab = ab.float()
        q = torch.where((d > 0) & (ab > 0), ab * d * d, torch.zeros_like(d))
        values = torch.sort(q[q > 0]).values
        q99 = values[min(values.numel() - 1, int(0.99 * values.numel()))]
        channels[2] = torch.clamp(q / q99, max=1.0)
    return torch.stack(channels).unsqueeze(0)


def state_dict_of(checkpoint):
    if isinstance(checkpoint, dict):
        for key in ("model", "state_dict", "model_state_dict"):
            if key in checkpoint and isinstance(checkpoint[key], dict):
                return checkpoint[key]
    return checkpoint


def to_torchscript(args):
    model = I2D(args.backbone)
    checkpoint = torch.load(args.checkpoint, map_location="cpu")
    state = {k[7:] if k.startswith("module.") else k: v for k, v in state_dict_of(checkpoint).items()}
    missing, unexpected = model.load_state_dict(state, strict=False)
    if missing or unexpected:
        sys.exit(f"{args.checkpoint}: not an I2D resnet{args.backbone} state dict "
                 f"(missing {len(missing)} keys, e.g. {missing[:3]}; unexpected {len(unexpected)}, e.g. {unexpected[:3]})")
    model.eval()
    example = torch.rand(1, 3, args.height, args.width)
    with torch.no_grad():
        traced = torch.jit.trace(model, example)
    traced.save(args.out)
    print(f"wrote {args.out} (I2D resnet{args.backbone}, traced at {args.width}x{args.height})")


def parity(args):
    torch.manual_seed(args.seed)
    model = I2D(args.backbone)
    # Non-trivial batch-norm statistics, so that eval mode is tested too.
    with torch.no_grad():
        for m in model.modules():
            if isinstance(m, nn.BatchNorm2d):
                m.running_mean.uniform_(-0.1, 0.1)
                m.running_var.uniform_(0.5, 1.5)
    model.eval()
    os.makedirs(args.dir, exist_ok=True)
    if args.input == "random":
        x = torch.rand(1, 3, args.height, args.width)
    else:  # a frame-like depth (mm, a few holes) and AB, made into the input as tofmpi does
        depth = 500 + 4500 * torch.rand(args.height, args.width)
        depth[torch.rand(args.height, args.width) < 0.02] = 0
        ab = torch.floor(3000 * torch.rand(args.height, args.width))
        depth.numpy().astype("float32").tofile(os.path.join(args.dir, "depth.f32"))
        ab.numpy().astype("float32").tofile(os.path.join(args.dir, "ab.f32"))
        x = make_input(depth, ab if args.input == "depth+ab" else None)
    with torch.no_grad():
        y = model(x)
        traced = torch.jit.trace(model, x)
    traced.save(os.path.join(args.dir, "model.pt"))
    # A plain dict: libtorch's unpickler does not read the OrderedDict (with _metadata) of
    # model.state_dict().
    torch.save({k: v for k, v in model.state_dict().items()}, os.path.join(args.dir, "state_dict.pth"))
    x.numpy().astype("float32").tofile(os.path.join(args.dir, "input.f32"))
    y.numpy().astype("float32").tofile(os.path.join(args.dir, "output.f32"))
    with open(os.path.join(args.dir, "shape.json"), "w") as f:
        json.dump({"backbone": args.backbone, "height": args.height, "width": args.width,
                   "input": args.input, "torch": torch.__version__}, f)
    print(f"wrote {args.dir}: resnet{args.backbone} {args.width}x{args.height}, output mean {float(y.mean()):.6f}")


def bench(args):
    """Median ms of eager inference (inference mode) on the weights of a parity folder."""
    import time
    torch.set_num_threads(args.threads)
    model = I2D(args.backbone)
    if args.weights:
        model.load_state_dict(torch.load(args.weights, map_location="cpu"))
    model.eval()
    x = torch.rand(1, 3, args.height, args.width)
    times = []
    with torch.inference_mode():
        model(x)
        for _ in range(args.repeat):
            t = time.perf_counter()
            model(x)
            times.append((time.perf_counter() - t) * 1000.0)
    times.sort()
    print(json.dumps({"backbone": args.backbone, "threads": args.threads, "width": args.width,
                      "height": args.height, "median_ms": times[len(times) // 2], "times_ms": times}))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    t = sub.add_parser("to-torchscript", help="reference checkpoint -> TorchScript")
    t.add_argument("checkpoint")
    t.add_argument("out")
    t.add_argument("--backbone", type=int, default=101, choices=sorted(LAYOUTS))
    t.add_argument("--width", type=int, default=640)
    t.add_argument("--height", type=int, default=480)
    p = sub.add_parser("parity", help="files for tofmpi's C++ parity test")
    p.add_argument("dir")
    p.add_argument("--backbone", type=int, default=18, choices=sorted(LAYOUTS))
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--width", type=int, default=96)
    p.add_argument("--height", type=int, default=64)
    p.add_argument("--input", default="random", choices=["random", "depth", "depth+ab"],
                   help="random values, or a model input made from a random depth (and AB)")
    b = sub.add_parser("bench", help="eager PyTorch inference time (the baseline of bench_model)")
    b.add_argument("--backbone", type=int, default=18, choices=sorted(LAYOUTS))
    b.add_argument("--weights", help="a state dict (parity folder's state_dict.pth)")
    b.add_argument("--threads", type=int, default=2)
    b.add_argument("--width", type=int, default=640)
    b.add_argument("--height", type=int, default=480)
    b.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    if torch is None:
        sys.exit("tofmpi-fpn: needs PyTorch (Debian: apt-get install python3-torch)")
    if args.command == "bench":
        return bench(args)
    torch.set_num_threads(2)
    (to_torchscript if args.command == "to-torchscript" else parity)(args)


if __name__ == "__main__":
    main()
