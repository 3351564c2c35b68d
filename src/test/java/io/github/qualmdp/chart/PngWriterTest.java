package io.github.qualmdp.chart;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;

import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.util.Random;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.Test;

class PngWriterTest {
    private static BufferedImage roundTrip(BufferedImage img) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        PngWriter.write(img, out);
        BufferedImage back = ImageIO.read(new ByteArrayInputStream(out.toByteArray()));
        assertNotNull(back, "ImageIO reads the file back");
        return back;
    }

    private static int[] rgb(BufferedImage img) {
        int[] px = img.getRGB(0, 0, img.getWidth(), img.getHeight(), null, 0, img.getWidth());
        for (int i = 0; i < px.length; i++) {
            px[i] &= 0xffffff;
        }
        return px;
    }

    @Test
    void noisyImagesOfOddSizesComeBackPixelForPixel() throws IOException {
        Random r = new Random(7);
        for (int[] size : new int[][] {{1, 1}, {3, 2}, {17, 31}, {64, 5}}) {
            BufferedImage img = new BufferedImage(size[0], size[1], BufferedImage.TYPE_INT_RGB);
            for (int y = 0; y < size[1]; y++) {
                for (int x = 0; x < size[0]; x++) {
                    img.setRGB(x, y, r.nextInt());
                }
            }
            BufferedImage back = roundTrip(img);
            assertEquals(size[0], back.getWidth());
            assertEquals(size[1], back.getHeight());
            assertArrayEquals(rgb(img), rgb(back));
        }
    }

    @Test
    void aDrawnChartLikeImageComesBackAsImageIoWritesIt() throws IOException {
        BufferedImage img = new BufferedImage(300, 200, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setColor(Color.WHITE);
        g.fillRect(0, 0, 300, 200);
        g.setColor(new Color(30, 120, 200));
        g.fillOval(40, 30, 150, 120);
        g.setColor(Color.RED);
        g.drawString("value 0.97", 120, 180);
        g.dispose();
        ByteArrayOutputStream viaImageIo = new ByteArrayOutputStream();
        ImageIO.write(img, "png", viaImageIo);
        BufferedImage reference = ImageIO.read(new ByteArrayInputStream(viaImageIo.toByteArray()));
        assertArrayEquals(rgb(reference), rgb(roundTrip(img)));
    }

    @Test
    void aSubImageAndOtherTypesGoThroughImageIo() throws IOException {
        BufferedImage argb = new BufferedImage(5, 4, BufferedImage.TYPE_INT_ARGB);
        argb.setRGB(2, 1, 0x80ff0000);
        BufferedImage back = roundTrip(argb);
        assertEquals(0x80ff0000, back.getRGB(2, 1));
        BufferedImage big = new BufferedImage(10, 10, BufferedImage.TYPE_INT_RGB);
        big.setRGB(4, 5, 0x123456);
        BufferedImage sub = big.getSubimage(3, 3, 4, 4);
        assertEquals(0x123456, roundTrip(sub).getRGB(1, 2) & 0xffffff);
    }
}
