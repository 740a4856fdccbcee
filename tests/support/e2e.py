"""The vehicle DBC's end-to-end CRC (CRC-8/SAE-J1850 over the identifier's two bytes, low first,
and payload bytes 0 to 6), written from the DBC's comment, independently of the C++ code."""


def crc8_sae_j1850(data):
    crc = 0xFF
    for byte in data:
        crc ^= byte
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1D) & 0xFF if crc & 0x80 else (crc << 1) & 0xFF
    return crc ^ 0xFF


def frame_crc(frame_id, payload):
    return crc8_sae_j1850([frame_id & 0xFF, frame_id >> 8] + list(payload[:7]))
