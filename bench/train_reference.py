"""Python reference for `cganrrt train --benchmark`: the identical pix2pix U-Net and PatchGAN in
PyTorch (Debian's python3-torch, the same libtorch), timed on the same training step: the paper's
(rgb head, L1 + GAN loss) or the probability head's (one sigmoid channel, weighted BCE + Dice, the
GAN loss weighted --lambda-gan, no discriminator step at 0), on --in-channels input channels.

    python3 bench/train_reference.py --image-size 256 --ngf 16 --ndf 16 --levels 8 \
        --d-layers 3 --batch 4 --threads 2 --steps 10 [--head probability --lambda-gan 0]

Prints one line: "python seconds_per_sample=<s> inference_ms_median=<ms>".
"""
import argparse
import time

import torch
import torch.nn as nn
import torch.nn.functional as F


class UNet(nn.Module):
    """Encoder C(ngf) without norm, then LeakyReLU-Conv-BN (innermost without BN); decoder
    ReLU-ConvT-BN, dropout in the three blocks after the innermost, skips by concatenation,
    outermost ConvT with bias + Tanh. Same layer rules as cganrrt::gan::UNetGeneratorImpl."""

    def __init__(self, ngf, levels, in_channels, out_channels, dropout=0.5):
        super().__init__()
        self.levels = levels
        self.p = dropout
        self.final = torch.tanh if out_channels == 3 else torch.sigmoid
        width = [ngf * (2 ** min(i, 3)) for i in range(levels)]
        self.down = nn.ModuleList()
        self.down_norm = nn.ModuleList()
        for i in range(levels):
            cin = in_channels if i == 0 else width[i - 1]
            self.down.append(nn.Conv2d(cin, width[i], 4, 2, 1, bias=False))
            if 0 < i < levels - 1:
                self.down_norm.append(nn.BatchNorm2d(width[i]))
        self.up = nn.ModuleList()
        self.up_norm = nn.ModuleList()
        for i in range(levels):
            cin = width[i] if i == levels - 1 else 2 * width[i]
            cout = out_channels if i == 0 else width[i - 1]
            self.up.append(nn.ConvTranspose2d(cin, cout, 4, 2, 1, bias=(i == 0)))
            if i > 0:
                self.up_norm.append(nn.BatchNorm2d(cout))

    def forward(self, x):
        n = self.levels
        skip = [self.down[0](x)]
        for i in range(1, n):
            h = self.down[i](F.leaky_relu(skip[i - 1], 0.2))
            if i < n - 1:
                h = self.down_norm[i - 1](h)
            skip.append(h)
        y = skip[n - 1]
        for i in range(n - 1, -1, -1):
            if i < n - 1:
                y = torch.cat([skip[i], y], 1)
            y = self.up[i](F.relu(y))
            if i == 0:
                return self.final(y)
            y = self.up_norm[i - 1](y)
            if n - 4 <= i <= n - 2:
                y = F.dropout(y, self.p, True)
        return y


def patch_gan(ndf, layers, channels):
    seq = [nn.Conv2d(channels, ndf, 4, 2, 1), nn.LeakyReLU(0.2)]
    width = ndf
    for i in range(1, layers + 1):
        nxt = ndf * (2 ** min(i, 3))
        seq += [nn.Conv2d(width, nxt, 4, 2 if i < layers else 1, 1, bias=False),
                nn.BatchNorm2d(nxt), nn.LeakyReLU(0.2)]
        width = nxt
    seq.append(nn.Conv2d(width, 1, 4, 1, 1))
    return nn.Sequential(*seq)


def reconstruction(fake, target, args):
    """cganrrt::gan::reconstruction_loss, weighted as in G's loss: lambda_l1 L1 or weighted BCE +
    Dice."""
    if args.head == "rgb":
        return args.lambda_l1 * F.l1_loss(fake, target)
    p = fake.clamp(1e-6, 1 - 1e-6)
    bce = F.binary_cross_entropy(p, target, 1 + (args.pos_weight - 1) * target)
    overlap = (p * target).sum((1, 2, 3))
    total = p.sum((1, 2, 3)) + target.sum((1, 2, 3))
    return bce + args.lambda_dice * (1 - ((2 * overlap + 1) / (total + 1)).mean())


def main():
    a = argparse.ArgumentParser()
    for name, default in [("image-size", 256), ("ngf", 16), ("ndf", 16), ("levels", 8),
                          ("d-layers", 3), ("batch", 4), ("threads", 2), ("steps", 10),
                          ("in-channels", 3)]:
        a.add_argument("--" + name, type=int, default=default)
    a.add_argument("--head", choices=["rgb", "probability"], default="rgb")
    for name, default in [("lambda-gan", 1.0), ("lambda-l1", 100.0), ("pos-weight", 4.0),
                          ("lambda-dice", 1.0)]:
        a.add_argument("--" + name, type=float, default=default)
    args = a.parse_args()
    torch.set_num_threads(args.threads)
    torch.manual_seed(1)
    out = 3 if args.head == "rgb" else 1
    g = UNet(args.ngf, args.levels, args.in_channels, out)
    d = patch_gan(args.ndf, args.d_layers, args.in_channels + out)
    opt_g = torch.optim.Adam(g.parameters(), 2e-4, betas=(0.5, 0.999))
    opt_d = torch.optim.Adam(d.parameters(), 2e-4, betas=(0.5, 0.999))
    s = args.image_size
    x = torch.rand(args.batch, args.in_channels, s, s) * 2 - 1
    if args.head == "rgb":
        t = torch.rand(args.batch, 3, s, s) * 2 - 1
    else:
        t = (torch.rand(args.batch, 1, s, s) < 0.2).float()

    def for_d(y):  # a probability is shown to D as 2 p - 1, the images' range
        return y if args.head == "rgb" else y * 2 - 1

    def step():
        fake = g(x)
        if args.lambda_gan > 0:
            opt_d.zero_grad()
            pf = d(torch.cat([x, for_d(fake.detach())], 1))
            pr = d(torch.cat([x, for_d(t)], 1))
            ld = 0.5 * (F.binary_cross_entropy_with_logits(pf, torch.zeros_like(pf)) +
                        F.binary_cross_entropy_with_logits(pr, torch.ones_like(pr)))
            ld.backward()
            opt_d.step()
        for p in d.parameters():
            p.requires_grad_(False)
        opt_g.zero_grad()
        lg = reconstruction(fake, t, args)
        if args.lambda_gan > 0:
            pred = d(torch.cat([x, for_d(fake)], 1))
            lg = lg + args.lambda_gan * F.binary_cross_entropy_with_logits(
                pred, torch.ones_like(pred))
        lg.backward()
        opt_g.step()
        for p in d.parameters():
            p.requires_grad_(True)

    step()
    t0 = time.perf_counter()
    for _ in range(args.steps):
        step()
    per_sample = (time.perf_counter() - t0) / (args.steps * args.batch)
    g.eval()
    times = []
    with torch.no_grad():
        for _ in range(21):
            t1 = time.perf_counter()
            g(x[:1])
            times.append(1e3 * (time.perf_counter() - t1))
    times = sorted(times[1:])
    print(f"python seconds_per_sample={per_sample:.6f} inference_ms_median={times[10]:.3f}")


if __name__ == "__main__":
    main()
