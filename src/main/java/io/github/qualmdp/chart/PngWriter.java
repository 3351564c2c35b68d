package io.github.qualmdp.chart;

import java.awt.image.BufferedImage;
import java.awt.image.DataBufferInt;
import java.awt.image.SinglePixelPackedSampleModel;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.util.zip.CRC32;
import java.util.zip.Deflater;

import javax.imageio.ImageIO;

/**
 * Writes images as PNG. An opaque {@link BufferedImage#TYPE_INT_RGB} image (every figure this
 * project draws) is encoded directly from its pixel array as 8-bit RGB, each row with the PNG
 * filter "Up" and the stream deflated at level {@value #LEVEL}: the same pixels as
 * {@link ImageIO}'s writer gives, at a fraction of its CPU time (that writer reads the pixels one
 * sample at a time and tries all five filters on every row). Any other image goes to
 * {@link ImageIO}.
 */
public final class PngWriter {
    /** The deflate level of the direct encoder. */
    static final int LEVEL = 4;
    private static final byte[] SIGNATURE = {(byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    private static final byte FILTER_UP = 2;

    private PngWriter() {
    }

    /** Writes {@code image} as a PNG file to {@code out} (which stays open). */
    public static void write(BufferedImage image, OutputStream out) throws IOException {
        if (image.getType() != BufferedImage.TYPE_INT_RGB
                || !(image.getRaster().getDataBuffer() instanceof DataBufferInt)
                || !(image.getSampleModel() instanceof SinglePixelPackedSampleModel)
                || image.getRaster().getParent() != null) {
            if (!ImageIO.write(image, "png", out)) {
                throw new IOException("no PNG writer");
            }
            return;
        }
        int w = image.getWidth();
        int h = image.getHeight();
        SinglePixelPackedSampleModel sm = (SinglePixelPackedSampleModel) image.getSampleModel();
        int stride = sm.getScanlineStride();
        DataBufferInt db = (DataBufferInt) image.getRaster().getDataBuffer();
        int[] px = db.getData();
        int offset = db.getOffset();
        out.write(SIGNATURE);
        byte[] ihdr = new byte[13];
        putInt(ihdr, 0, w);
        putInt(ihdr, 4, h);
        ihdr[8] = 8; // bit depth
        ihdr[9] = 2; // colour type: RGB
        // compression, filter method, interlace: 0
        chunk(out, "IHDR", ihdr, ihdr.length);
        Deflater deflater = new Deflater(LEVEL);
        try {
            ByteArrayOutputStream idat = new ByteArrayOutputStream(w * h / 8 + 1024);
            byte[] buf = new byte[64 * 1024];
            int rowBytes = 3 * w;
            byte[] prev = new byte[rowBytes];
            byte[] cur = new byte[rowBytes];
            byte[] line = new byte[rowBytes + 1];
            line[0] = FILTER_UP;
            for (int y = 0; y < h; y++) {
                int base = offset + y * stride;
                for (int x = 0, b = 0; x < w; x++, b += 3) {
                    int rgb = px[base + x];
                    cur[b] = (byte) (rgb >>> 16);
                    cur[b + 1] = (byte) (rgb >>> 8);
                    cur[b + 2] = (byte) rgb;
                }
                for (int b = 0; b < rowBytes; b++) {
                    line[b + 1] = (byte) (cur[b] - prev[b]);
                }
                byte[] t = prev;
                prev = cur;
                cur = t;
                deflater.setInput(line, 0, line.length);
                while (!deflater.needsInput()) {
                    int n = deflater.deflate(buf, 0, buf.length, Deflater.NO_FLUSH);
                    idat.write(buf, 0, n);
                }
            }
            deflater.finish();
            while (!deflater.finished()) {
                int n = deflater.deflate(buf, 0, buf.length, Deflater.NO_FLUSH);
                idat.write(buf, 0, n);
            }
            chunk(out, "IDAT", idat.toByteArray(), idat.size());
        } finally {
            deflater.end();
        }
        chunk(out, "IEND", new byte[0], 0);
    }

    private static void chunk(OutputStream out, String type, byte[] data, int length) throws IOException {
        byte[] head = new byte[8];
        putInt(head, 0, length);
        byte[] t = type.getBytes(StandardCharsets.US_ASCII);
        System.arraycopy(t, 0, head, 4, 4);
        CRC32 crc = new CRC32();
        crc.update(t);
        crc.update(data, 0, length);
        out.write(head);
        out.write(data, 0, length);
        byte[] tail = new byte[4];
        putInt(tail, 0, (int) crc.getValue());
        out.write(tail);
    }

    private static void putInt(byte[] b, int at, int v) {
        b[at] = (byte) (v >>> 24);
        b[at + 1] = (byte) (v >>> 16);
        b[at + 2] = (byte) (v >>> 8);
        b[at + 3] = (byte) v;
    }
}
