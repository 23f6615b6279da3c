"""NoMaD's three parts under upstream's attribute names (vision_encoder, noise_pred_net, dist_pred_net),
so that a state_dict has the layout of upstream's nomad.pth (tools/export_onnx.py nomad can read it)."""

from typing import Dict

import torch.nn as nn


class NoMaDParts(nn.Module):
    """Holds the encoder, the noise-prediction U-Net and the distance head."""

    def __init__(self, parts: Dict[str, nn.Module]):
        """``parts``: {"encoder", "unet", "dist"} as built by presets.build."""
        super().__init__()
        self.vision_encoder = parts["encoder"]
        self.noise_pred_net = parts["unet"]
        self.dist_pred_net = parts["dist"]

    def parts(self) -> Dict[str, nn.Module]:
        """The export names of the parts."""
        return {"encoder": self.vision_encoder, "unet": self.noise_pred_net, "dist": self.dist_pred_net}
