package org.robolanes.lanes.ide.serializer;

import java.util.ArrayList;
import java.util.List;

import org.eclipse.xtext.formatting2.regionaccess.IComment;
import org.eclipse.xtext.formatting2.regionaccess.IHiddenRegion;
import org.eclipse.xtext.formatting2.regionaccess.IHiddenRegionPart;
import org.eclipse.xtext.formatting2.regionaccess.ISequentialRegion;
import org.eclipse.xtext.formatting2.regionaccess.ITextRegionAccess;
import org.eclipse.xtext.formatting2.regionaccess.ITextRegionAccessDiff;
import org.eclipse.xtext.formatting2.regionaccess.ITextSegment;
import org.eclipse.xtext.formatting2.regionaccess.ITextSegmentDiff;
import org.eclipse.xtext.formatting2.regionaccess.ITextReplacement;
import org.eclipse.xtext.ide.serializer.impl.RegionDiffFormatter;

/**
 * Formats what a model change inserted, including the whitespace in front of it. Xtext 2.42 formats
 * each changed span from its first to its last region but then keeps only the edits inside the
 * modified regions, which leaves out the hidden region before an inserted element: a new action
 * would start at column 0 instead of being indented. Here each changed span keeps all the edits the
 * formatter made within it; when spans overlap, the default behaviour applies. Comments in a
 * changed span stay as they were ({@link CommentKeeper}).
 */
public class IndentingRegionDiffFormatter extends RegionDiffFormatter {

	@Override
	protected List<ITextReplacement> mergeReplacements(ITextRegionAccessDiff regions, List<ITextReplacement> replacements) {
		ITextRegionAccess original = regions.getOriginalTextRegionAccess();
		List<ITextReplacement> merged = new ArrayList<>();
		int previousEnd = -1;
		for (ITextSegmentDiff difference : regions.getRegionDifferences()) {
			int originalStart = difference.getOriginalFirstRegion().getOffset();
			int originalEnd = difference.getOriginalLastRegion().getEndOffset();
			if (originalStart < previousEnd) {
				return super.mergeReplacements(regions, replacements);
			}
			previousEnd = originalEnd;
			int start = difference.getModifiedFirstRegion().getOffset();
			ITextSegment span = regions.regionForOffset(start, difference.getModifiedLastRegion().getEndOffset() - start);
			List<ITextReplacement> inside = replacements.stream().filter(span::contains).toList();
			String text = inside.isEmpty() ? span.getText() : regions.getRewriter().renderToString(span, inside);
			String before = original.regionForDocument().getText().substring(originalStart, originalEnd);
			text = CommentKeeper.keep(before, comments(original, originalStart, originalEnd), text);
			merged.add(original.getRewriter().createReplacement(originalStart, originalEnd - originalStart, text));
		}
		return merged;
	}

	/** The comments of the original text from {@code start} to {@code end}, without their line breaks. */
	private static List<String> comments(ITextRegionAccess original, int start, int end) {
		List<String> comments = new ArrayList<>();
		ISequentialRegion first = original.regionForRootEObject().getPreviousHiddenRegion();
		for (ISequentialRegion region = first; region != null && region.getOffset() < end; region = region.getNextSequentialRegion()) {
			if (region instanceof IHiddenRegion hidden) {
				for (IHiddenRegionPart part : hidden.getParts()) {
					if (part instanceof IComment comment && comment.getOffset() >= start && comment.getEndOffset() <= end) {
						comments.add(comment.getText().stripTrailing());
					}
				}
			}
		}
		return comments;
	}
}
