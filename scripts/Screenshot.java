import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.Toolkit;
import java.io.File;
import javax.imageio.ImageIO;

/**
 * Takes a screenshot of the whole (X) display: moves the mouse to (x, y) first, so that the
 * viewer's hover line shows, then writes a PNG; exits with status 3, writing nothing, when the
 * screen is one colour (nothing is shown). Usage: java scripts/Screenshot.java OUT.png [X Y].
 */
public class Screenshot {
    public static void main(String[] a) throws Exception {
        Robot r = new Robot();
        if (a.length >= 3) {
            r.mouseMove(Integer.parseInt(a[1]), Integer.parseInt(a[2]));
            r.delay(300);
            r.mouseMove(Integer.parseInt(a[1]) + 2, Integer.parseInt(a[2]) + 1);
            r.delay(700);
        }
        Rectangle screen = new Rectangle(Toolkit.getDefaultToolkit().getScreenSize());
        java.awt.image.BufferedImage img = r.createScreenCapture(screen);
        int first = img.getRGB(0, 0);
        boolean blank = true;
        for (int y = 0; y < img.getHeight() && blank; y += 7) {
            for (int x = 0; x < img.getWidth() && blank; x += 7) {
                blank = img.getRGB(x, y) == first;
            }
        }
        if (blank) {
            System.err.println("the screen is blank (the viewer shows nothing); no screenshot written");
            System.exit(3);
        }
        ImageIO.write(img, "png", new File(a[0]));
        System.out.println("wrote " + a[0] + " (" + screen.width + "x" + screen.height + ")");
    }
}
